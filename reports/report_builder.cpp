#include "reports/report_builder.hpp"

#include "reports/robust_part.hpp"
#include "reports/run_notes.hpp"

#include "reports/case_labels.hpp"
#include "reports/charts.hpp"
#include "reports/control_rates.hpp"
#include "reports/html.hpp"
#include "reports/headline.hpp"
#include "reports/html_table.hpp"
#include "reports/motion_html.hpp"
#include "reports/paper_comparison.hpp"
#include "reports/paper_figures.hpp"
#include "reports/paper_findings.hpp"
#include "reports/paper_glossary.hpp"
#include "reports/paper_verdict.hpp"
#include "reports/placement_baselines.hpp"
#include "reports/sensitivity.hpp"
#include "reports/plant_comparison_table.hpp"
#include "reports/reconstruction_gap.hpp"
#include "reports/player_frames.hpp"
#include "reports/validity_summary.hpp"
#include "reports/view3d.hpp"
#include "solver/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace tensegrity::reports {

std::string content_security_policy(const std::vector<std::string>& scripts, const std::vector<std::string>& styles,
                                    bool linked_files) {
  auto sources = [](const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) out += " 'sha256-" + sha256_base64(item) + "'";
    return out.empty() ? std::string(" 'none'") : out;
  };
  return "default-src 'none'; script-src" + sources(scripts) + "; style-src" + sources(styles) +
         "; img-src data:" + (linked_files ? " file:" : "") +
         "; font-src data:; base-uri 'none'; form-action 'none'";
}

ReportAssets load_assets(const std::string& source_dir) {
  const fs::path root(source_dir);
  ReportAssets a;
  const fs::path uplot = root / "node_modules" / "uplot" / "dist";
  if (!fs::exists(uplot / "uPlot.iife.min.js") || !fs::exists(uplot / "uPlot.min.css"))
    throw std::runtime_error((uplot / "uPlot.iife.min.js").string() +
                             ": uPlot is not installed; run `npm ci` in " + root.string() +
                             " (scripts/setup.sh does) and try again");
  a.uplot_js = read_text_file((uplot / "uPlot.iife.min.js").string());
  a.uplot_css = read_text_file((uplot / "uPlot.min.css").string());
  const fs::path three = root / "node_modules" / ".tensegrity" / "three-report.js";
  if (!fs::exists(three))
    throw std::runtime_error(three.string() + ": the report's three.js bundle is missing; run `npm ci` in " +
                             root.string() + " (it bundles node_modules/three; scripts/setup.sh does) and try again");
  a.three_js = read_text_file(three.string());
  const fs::path assets = root / "assets" / "report";
  a.page_template = read_text_file((assets / "report.html").string());
  a.report_css = read_text_file((assets / "report.css").string());
  a.report_js = read_text_file((assets / "report.js").string());
  a.view3d_js = read_text_file((assets / "view3d.js").string());
  for (const std::string* js : {&a.uplot_js, &a.three_js, &a.report_js, &a.view3d_js})
    if (js->find("</script") != std::string::npos)
      throw std::runtime_error("a script to inline contains \"</script\"; it cannot be inlined");
  a.paper = load_paper_tables((root / "assets" / "paper-tables").string());
  return a;
}

std::string relative_url(const std::string& path, const std::string& base_dir) {
  std::error_code ec;
  fs::path rel = fs::relative(fs::absolute(path), fs::absolute(base_dir), ec);
  if (ec || rel.empty()) rel = fs::absolute(path);
  std::string out;
  const char* hex = "0123456789ABCDEF";
  for (unsigned char c : rel.generic_string()) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

namespace {

std::string nodes_text(const std::vector<std::string>& labels) { return format_actuators(labels); }

// 4 significant digits; very small or large magnitudes in exponent form.
std::string number_text(double v) {
  if (!std::isfinite(v)) return "-";
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e7)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3e", v);
    return buf;
  }
  return significant(v, 4);
}

// Free-form JSON (provenance, check results, parameters) as nested lists.
std::string json_html(const nlohmann::json& j) {
  if (j.is_null()) return "-";
  if (j.is_string()) return escape_html(j.get<std::string>());
  if (j.is_boolean()) return j.get<bool>() ? "yes" : "no";
  if (j.is_number()) return escape_html(number_text(j.get<double>()));
  if (j.is_array()) {
    // Short scalars inline ("1, 2, 3"); sentences (reconstruction choices) as a list.
    bool scalars = std::all_of(j.begin(), j.end(), [](const auto& e) {
      return e.is_primitive() && !(e.is_string() && e.template get<std::string>().size() > 40);
    });
    if (scalars && j.size() <= 24) {
      std::string s;
      for (const auto& e : j) append_item(s, ", ", json_html(e));
      return s.empty() ? "(none)" : s;
    }
    std::string s = "<ul>";
    for (const auto& e : j) s += "<li>" + json_html(e) + "</li>";
    return s + "</ul>";
  }
  std::string s = "<dl class=\"kv\">";
  for (auto it = j.begin(); it != j.end(); ++it)
    s += "<dt>" + escape_html(it.key()) + "</dt><dd>" + json_html(it.value()) + "</dd>";
  return s + "</dl>";
}

// Natural frequencies listed per prestress state.
constexpr int kStateModes = 6;

class Page {
 public:
  Page(const ReportInput& in, const ReportAssets& assets, const BuildOptions& options)
      : in_(in), assets_(assets), options_(options) {
    data_["charts"] = nlohmann::json::object();
    data_["players"] = nlohmann::json::object();
    data_["views"] = nlohmann::json::object();
  }

  BuiltReport build() {
    std::string body;
    body += "<main id=\"main\">\n";
    body += summary();
    if (has_paper_roles()) body += paper_tables();
    for (const auto& s : in_.structures) body += structure(s);
    body += metadata();
    if (has_paper_roles()) body += glossary();
    body += "</main>\n";
    body = header() + nav() + body;

    std::vector<std::string> scripts{assets_.uplot_js, assets_.report_js};
    if (!data_["views"].empty()) {
      scripts.push_back(assets_.three_js);
      scripts.push_back(assets_.view3d_js);
    }
    const std::vector<std::string> styles{assets_.uplot_css, assets_.report_css};
    BuiltReport out;
    embed_player_frames(template_size(body, scripts, styles), out);
    std::string size_note = budget_note(out);
    const std::string marker = "<!--report-size-->";
    body.replace(body.find(marker), marker.size(), size_note);
    out.html = fill(body, scripts, styles);
    if (out.html.size() > options_.size_budget_bytes)
      out.warnings.push_back("the report is " + megabytes(out.html.size()) + ", over its budget of " +
                             megabytes(options_.size_budget_bytes));
    return out;
  }

 private:
  std::string fill(const std::string& body, const std::vector<std::string>& scripts,
                   const std::vector<std::string>& styles) const {
    std::string script_html, style_html;
    for (const auto& js : scripts) script_html += "<script>" + js + "</script>\n";
    for (const auto& css : styles) style_html += "<style>" + css + "</style>\n";
    std::map<std::string, std::string> values{
        {"TITLE", escape_html(in_.title)},
        {"CSP", escape_html(content_security_policy(scripts, styles, options_.frames == BuildOptions::Frames::Link))},
        {"STYLES", style_html},
        {"BODY", body},
        {"DATA", json_for_script(data_)},
        {"SCRIPTS", script_html},
    };
    return fill_template(assets_.page_template, values, "assets/report/report.html");
  }

  // Bytes of the page without the player frames still to embed.
  size_t template_size(const std::string& body, const std::vector<std::string>& scripts,
                       const std::vector<std::string>& styles) const {
    return fill(body, scripts, styles).size() + 64;  // + the size note
  }

  static std::string megabytes(size_t bytes) { return fixed(static_cast<double>(bytes) / 1e6, 1) + " MB"; }

  // The player frames as WebP at the largest width (up to the rendered one)
  // whose estimated total fits what the budget leaves: bytes scale with the
  // pixel count, estimated from a few frames of every sequence.
  void embed_player_frames(size_t other_bytes, BuiltReport& out) {
    if (pending_.empty()) return;
    const double room = static_cast<double>(options_.size_budget_bytes) - static_cast<double>(other_bytes);
    const PlayerFrames done = reports::embed_player_frames(
        pending_, room, {options_.player_quality, options_.player_min_width, encode_threads()}, data_["players"]);
    out.player_frames = done.frames;
    out.player_width = done.width;
    if (done.width < done.full_width)
      notes_.push_back("player frames scaled from " + std::to_string(done.full_width) + " to " +
                       std::to_string(done.width) +
                       " px wide to keep the report within its size budget (key frames keep the full size)");
  }

  std::string budget_note(const BuiltReport& out) const {
    std::string s = "<p class=\"note\" id=\"report-size\">Size budget of this file: " +
                    megabytes(options_.size_budget_bytes) + ".";
    if (out.player_frames)
      s += " " + std::to_string(out.player_frames) + " player frames embedded as WebP, " +
           std::to_string(out.player_width) + " px wide.";
    for (const auto& n : notes_) s += " " + escape_html(n) + ".";
    return s + "</p>";
  }

  bool has_paper_roles() const {
    return std::any_of(in_.structures.begin(), in_.structures.end(),
                       [](const StructureReport& s) { return !s.paper_role.empty(); });
  }

  void add_toc(const std::string& id, const std::string& title, int level) {
    toc_.push_back({id, title, level});
  }

  std::string section_open(const std::string& id, const std::string& title, int level) {
    add_toc(id, title, level);
    std::string h = level == 1 ? "h2" : "h3";
    return "<section id=\"" + escape_html(id) + "\" data-section=\"" + escape_html(id) + "\">\n<" + h +
           ">" + escape_html(title) + "</" + h + ">\n";
  }

  std::string chart(const ChartSpec& c, const std::string& caption) {
    data_["charts"][c.id] = c.to_json();
    const std::string id = escape_html(c.id);
    return "<figure class=\"chart-box\"><div class=\"chart\" id=\"" + id + "\" data-chart=\"" + id +
           "\"></div><div class=\"chart-actions\"><button type=\"button\" class=\"export-png\" data-chart=\"" + id +
           "\">Save PNG</button><button type=\"button\" class=\"export-csv\" data-chart=\"" + id +
           "\">Save CSV</button></div><figcaption>" + escape_html(caption) + "</figcaption></figure>\n";
  }

  std::string next_id(const std::string& prefix) { return prefix + "-" + std::to_string(++counter_); }

  std::string header() const {
    std::string version = in_.metadata.value("version", std::string());
    return "<a class=\"skip-link\" href=\"#main\">Skip to the report</a><header><h1>" + escape_html(in_.title) + "</h1><p class=\"sub\">Fast model predictive control (FMPC) of "
           "standard and clustered tensegrities with actuators placed by an artificial fish swarm algorithm (AFSA)" +
           (version.empty() ? std::string() : " &middot; tensegrity " + escape_html(version)) + "</p></header>\n";
  }

  std::string nav() const {
    std::string s = "<nav id=\"toc\"><strong>Contents</strong><ul>";
    for (const auto& t : toc_)
      s += std::string("<li class=\"l") + std::to_string(t.level) + "\"><a href=\"#" + escape_html(t.id) + "\">" +
           escape_html(t.title) + "</a></li>";
    return s + "</ul></nav>\n";
  }

  // Largest max displacement over the observed nodes of a case, and where.
  static std::pair<double, int> peak(const CaseResult& c, const CaseResult* ref) {
    const CaseResult& basis = ref ? *ref : c;
    double best = -1.0;
    int node = 0;
    for (int id : basis.observed_nodes())
      if (basis.max_abs(id) > best) {
        best = basis.max_abs(id);
        node = id;
      }
    return {c.max_abs(node), node};
  }

  // Verdict first: per structure the paper's headline numbers beside ours,
  // the paper's findings checked on our runs, the validity of the runs.
  std::string summary() {
    std::string s = section_open("summary", has_paper_roles() ? "Verdict" : "Summary", 1);
    if (has_paper_roles()) s += verdict_html();
    HtmlTable t;
    t.id = "summary-table";
    t.head.push_back({th("Structure"), th("Case"), th("Quantity"), th("paper"), th("ours"), th("\u0394")});
    for (const auto& st : in_.structures) {
      const Headline h = headline(st, assets_.paper);
      const std::string case_text = h.controlled_case >= 0 ? case_title(st.cases[h.controlled_case]) : "-";
      for (const auto& r : h.rows) {
        const double d = std::isfinite(r.paper) ? r.ours - r.paper : kNaN;
        t.body.push_back({td(st.title), td(case_text), td(r.quantity), td(fixed(r.paper, r.decimals), "num paper"),
                          td(fixed(r.ours, r.decimals), "num ours"),
                          td(std::isfinite(d) ? (d > 0 ? "+" : "") + fixed(d, r.decimals) : "-", "num diff")});
      }
    }
    t.notes.push_back("Paper: Table 4 (beams, the node with the largest uncontrolled displacement there), Table 8 "
                      "(tower, top node) and Table 10 (best objective). Control rate = (uncontrolled - controlled) / "
                      "uncontrolled of the displacement measure: peak = max |u| over the run (the paper's), steady "
                      "state = max |u| over the last " + std::to_string(kSteadyLoadPeriods) +
                      " load periods, RMS = root mean square over the run. Our structures are reconstructions "
                      "(see each model's provenance).");
    // With a verdict in words above, the tables it rests on open on demand.
    const bool verdict = has_paper_roles();
    s += (verdict ? collapsed("Show the headline numbers as a table") + t.to_html() + "</details>" : t.to_html());
    if (verdict) s += findings_html();
    s += verdict ? collapsed("Show the validity checks of every run") + validity_html() + "</details>" : validity_html();
    return s + "</section>\n";
  }

  // The verdict in sentences (paper_verdict.hpp): per structure its headline
  // node and case, one line per comparison on each plant.
  std::string verdict_html() {
    const PaperVerdict v = paper_verdict(in_, assets_.paper, gaps());
    auto lines = [](const std::vector<VerdictLine>& ls) {
      std::string s = "<ul class=\"verdict-lines\">";
      for (const auto& l : ls) {
        const std::string o = outcome_text(l.outcome);
        const std::string cls = l.outcome == Outcome::Reproduces ? "pass"
                                : l.outcome == Outcome::DoesNotReproduce ? "warn" : "";
        s += "<li data-topic=\"" + escape_html(l.topic) + "\" data-outcome=\"" + escape_html(o) + "\">" +
             (l.outcome == Outcome::Note ? std::string() : "<span class=\"verdict " + cls + "\">" + escape_html(o) + "</span> ") +
             escape_html(l.sentence) + "</li>";
      }
      return s + "</ul>";
    };
    std::string s = "<p class=\"citation\" id=\"citation\">" + escape_html(v.citation) + "</p>";
    for (const auto& sv : v.structures) {
      s += "<div class=\"verdict-structure\" data-structure=\"" + escape_html(sv.role) + "\"><h3>" +
           escape_html(sv.title) + ": node " + std::to_string(sv.node) + ", " + escape_html(lower_first(sv.headline_case)) +
           "</h3><p class=\"plant\">On the linear model (the model's prestress, as in the paper's tables)</p>" +
           lines(sv.linear) + "<p class=\"plant\">On the structure (geometrically nonlinear, from the settled prestress)</p>" +
           lines(sv.structure) + "</div>";
    }
    s += "<h3>Across the structures</h3>" + lines(v.overall);
    s += "<p class=\"note\">Criteria: an uncontrolled peak reproduces within " +
         fixed(100.0 * kPeakAgreementRelative, 0) + " % of the paper's, a control rate within " +
         fixed(kRateAgreementPoints, 0) + " percentage points, a placement within " +
         fixed(100.0 * kPlacementAgreementRelative, 0) + " % of the best eq. 40 objective. The paper's tables follow.</p>";
    return s;
  }

  const std::vector<ReconstructionGap>& gaps() {
    if (!gaps_) gaps_ = reconstruction_gaps(in_, assets_.paper);
    return *gaps_;
  }

  // Each of the paper's findings on the linear model and on the structure.
  std::string findings_html() {
    std::string s = "<h3 id=\"findings\">The paper's findings, on the linear model and on the structure</h3>"
                    "<ol class=\"findings\">";
    const std::vector<Finding> linear = paper_findings(in_, assets_.paper);
    const std::vector<Finding> structure = paper_findings_on_structure(in_, assets_.paper);
    auto part = [](const char* where, const Finding& f) {
      const std::string v = finding_verdict_text(f.verdict);
      const std::string cls =
          f.verdict == FindingVerdict::Holds ? "pass" : (f.verdict == FindingVerdict::NotComputed ? "" : "warn");
      std::string s = "<p class=\"finding-part\" data-plant=\"" + std::string(where) + "\">" + where +
                      ": <span class=\"verdict " + cls + "\" data-verdict=\"" + escape_html(v) + "\">" +
                      escape_html(v) + "</span>";
      if (f.verdict != FindingVerdict::NotComputed)
        s += " (" + std::to_string(f.supporting) + " of " + std::to_string(f.compared) + "; criterion: " +
             escape_html(f.criterion) + ")";
      return s + ". " + escape_html(f.evidence) + ".</p>";
    };
    for (size_t k = 0; k < linear.size(); ++k) {
      const Finding& f = linear[k];
      s += "<li data-finding=\"" + std::to_string(f.number) + "\"><strong>" + escape_html(f.claim) + "</strong>" +
           part("On the linear model", f) + (k < structure.size() ? part("On the structure", structure[k]) : "") +
           "</li>";
    }
    return s + "</ol>";
  }

  // Pass / warn counts per validity check over each structure's runs, the
  // nonlinear plant's runs (linear model vs the structure) beside them.
  std::string validity_html() {
    HtmlTable t;
    t.id = "summary-validity";
    t.caption = "Validity of the runs: would the numbers hold on the structure? (docs/nonlinear.md)";
    std::vector<Cell> head{th("Structure"), th("Runs"), th("Equilibrium of the given prestress")};
    for (const auto& c : validity_checks()) head.push_back(th(validity_check_title(c)));
    t.head.push_back(head);
    for (const auto& st : in_.structures) {
      std::vector<const CaseResult*> runs;
      for (const auto& c : st.cases) runs.push_back(&c);
      std::vector<const CaseResult*> nonlinear;
      if (st.plant_comparison)
        for (const auto& c : st.plant_comparison->cases)
          if (!c.dir.empty()) nonlinear.push_back(&c);
      const double residual = st.check ? st.check->equilibrium.residual_relative : kNaN;
      const double tolerance = st.check ? st.check->tolerance : kNaN;
      auto row = [&](const std::string& what, const std::vector<const CaseResult*>& rs, bool with_residual) {
        std::vector<Cell> r{td(st.title), td(what),
                            with_residual && std::isfinite(residual)
                                ? td((residual > tolerance ? "fail: residual " : "pass: residual ") +
                                         fixed(100.0 * residual, 1) + " % of the largest member force",
                                     residual > tolerance ? "warn" : "pass")
                                : td("-")};
        for (const auto& c : validity_checks()) {
          const VerdictCount n = count_verdicts(rs, c);
          r.push_back(td(n.text(), n.warn > 0 ? "warn" : (n.pass > 0 ? "pass" : "")));
        }
        t.body.push_back(std::move(r));
      };
      row(std::to_string(runs.size()) + " runs on the model's prestress", runs, true);
      if (!nonlinear.empty())
        row(std::to_string(nonlinear.size()) + " runs from the settled prestress (linear and nonlinear plant)", nonlinear,
            false);
      else if (st.plant_comparison && !st.plant_comparison->file.ok)
        t.body.push_back({td(st.title), td("linear model vs the structure: not run"),
                          td(st.plant_comparison->file.reason, "warn")});
    }
    t.notes.push_back("Equilibrium: the largest nodal residual of the model's prestress over the largest member "
                      "force (check.json), fail above the check's tolerance (equilibrium_tolerance_relative). Each check is pass / warn per run with the thresholds of docs/nonlinear.md.");
    return t.to_html();
  }

  std::string structure(const StructureReport& st) {
    const std::string base = "structure-" + st.key;
    std::string s = section_open(base, st.title, 1);
    s += model_part(st, base);
    s += check_part(st, base);
    s += cases_part(st, base);
    s += plant_part(st, base);
    s += histories_part(st, base);
    s += optimization_part(st, base);
    s += robust_part(st, base);
    if (st.paper_role == kRoleTower) s += paper_figures_part(st, base);
    s += view3d_part(st, base);
    s += frames_part(st, base);
    return s + "</section>\n";
  }

  std::string model_part(const StructureReport& st, const std::string& base) {
    std::string s = section_open(base + "-model", "Model", 2);
    const ModelSummary& m = st.model;
    s += "<div class=\"model-grid\">";
    if (!st.picture.empty() && fs::exists(st.picture))
    {
      const EmbeddedImage picture = embed_png_as_webp(st.picture, options_.key_frame_encoding);
      s += "<figure class=\"picture\"><img alt=\"rendering of " + escape_html(st.title) + "\" src=\"" + picture.uri +
           "\" width=\"" + std::to_string(picture.width) + "\" height=\"" + std::to_string(picture.height) +
           "\"><figcaption>The prestressed structure at rest.</figcaption></figure>";
    }
    s += "<div>";
    if (!m.loaded) {
      s += "<p class=\"warn\">The model file " + escape_html(m.file) + " could not be read (" + escape_html(m.error) +
           "); counts and provenance are missing.</p>";
    } else {
      if (!m.description.empty()) s += "<p>" + escape_html(m.description) + "</p>";
      HtmlTable t;
      t.id = base + "-counts";
      t.head.push_back({th("Nodes"), th("Free"), th("Supported"), th("Struts"), th("Cables"),
                        th("Clustered cables"), th("Clustered segments"), th("Loads")});
      t.body.push_back({td(std::to_string(m.nodes), "num"), td(std::to_string(m.free_nodes), "num"),
                        td(std::to_string(m.supported_nodes), "num"), td(std::to_string(m.struts), "num"),
                        td(std::to_string(m.cables), "num"), td(std::to_string(m.clustered_cables), "num"),
                        td(std::to_string(m.clustered_segments), "num"), td(std::to_string(m.loads), "num")});
      s += "<p class=\"file\">Model file: <code>" + escape_html(m.file) + "</code></p>" + t.to_html();
    }
    s += "</div></div>";
    if (m.loaded) {
      s += m.provenance.is_null() ? "<p class=\"warn\">The model file gives no provenance.</p>"
                                  : "<details class=\"provenance\"><summary>Provenance and reconstruction "
                                    "choices</summary>" + json_html(m.provenance) + "</details>";
      nlohmann::json settings;
      if (!m.analysis.is_null()) settings["analysis"] = m.analysis;
      if (!m.damping.is_null()) settings["damping"] = m.damping;
      if (!m.control.is_null()) settings["control"] = m.control;
      if (!settings.is_null())
        s += "<details class=\"settings\"><summary>Analysis, damping and control settings (the model file's "
             "keys; SI units: s, N, m)</summary>" + json_html(settings) + "</details>";
    }
    return s + "</section>\n";
  }

  std::string check_part(const StructureReport& st, const std::string& base) {
    std::string s = section_open(base + "-check", "Checks", 2);
    if (!st.check_error.empty()) return s + "<p class=\"warn\">" + escape_html(st.check_error) + "</p></section>\n";
    if (!st.check) return s + "<p>No check results (no check.json beside the runs).</p></section>\n";
    const CheckReport& c = *st.check;  // docs/check-output.md
    HtmlTable t;
    t.id = base + "-check-table";
    t.head.push_back({th("Check"), th("Result")});
    auto row = [&](const std::string& k, const std::string& v, const std::string& cls = "") {
      t.body.push_back({td(k), td(v, cls)});
    };
    row("equilibrium residual of the given prestress, max over free nodes (N)",
        number_text(c.equilibrium.residual_max_N) + " at node " + std::to_string(c.equilibrium.residual_max_node_id),
        "num");
    row("residual / largest member force", number_text(c.equilibrium.residual_relative), "num");
    row("member force signs (cables pull, struts push)",
        c.signs_ok ? "all correct" : std::to_string(c.sign_offenders.size()) + " wrong");
    row("stability (tangent stiffness K)",
        c.stable() ? "stable: K positive definite"
                   : "not stable: " + std::to_string(c.stiffness.nonpositive_eigenvalue_count) +
                         " non-positive eigenvalue(s) of K");
    row("smallest eigenvalue of K (N/m)", number_text(c.stiffness.min_eigenvalue_N_per_m), "num");
    const SubspaceCounts& em = c.equilibrium_matrix;
    row("self-stress states s / mechanisms m (rigid-body)",
        std::to_string(em.self_stress_count) + " / " + std::to_string(em.mechanism_count) + " (" +
            std::to_string(em.rigid_body_mode_count) + ")");
    if (c.corrected)
      row("closest self-equilibrated prestress",
          std::string(to_string(c.corrected->status)) +
              (c.corrected->found() ? ", relative change " + number_text(c.corrected->relative_change) : std::string()));
    std::string f;
    for (double v : c.frequencies_hz) append_item(f, ", ", number_text(v));
    row("lowest natural frequencies (Hz)", f.empty() ? "-" : f, "num");
    s += t.to_html();
    if (c.corrected) s += "<p class=\"note\">" + escape_html(c.corrected->message) + "</p>";
    return s + "</section>\n";
  }

  std::string cases_part(const StructureReport& st, const std::string& base) {
    std::string s = section_open(base + "-cases", "Runs", 2);
    if (st.cases.empty()) return s + "<p>No simulate runs.</p></section>\n";
    int unc = st.uncontrolled_case();
    const CaseResult* u = unc >= 0 ? &st.cases[unc] : nullptr;
    auto [umax, node] = u ? peak(*u, nullptr) : std::pair<double, int>{kNaN, 0};
    if (u && !st.paper_role.empty()) {  // one headline node per structure, as the verdict's
      node = headline_node(st, assets_.paper);
      umax = u->max_abs(node);
    }
    HtmlTable t;
    t.id = base + "-case-table";
    t.head.push_back({th("Case"), th("Controller"), th("Actuators"), th("Saturation (N)"), th("Objective, eq. 40 (m)"),
                      th(u ? "Max |u| node " + std::to_string(node) + " (m)" : "Max |u| (m)"), th("Control rate, peak (%)"),
                      th("Control rate, steady (%)"), th("Control rate, RMS (%)"), th("Peak force (N)"),
                      th("RMS force (N)"), th("Wall time (s)")});
    for (size_t k = 0; k < st.cases.size(); ++k) {
      const auto& c = st.cases[k];
      double m = u ? c.max_abs(node) : peak(c, nullptr).first;
      const ControlRates rates = u && c.controlled() ? case_rates(*u, c, node, st.model.load_hz) : ControlRates{};
      std::string sat = std::isfinite(c.saturation_N())
                            ? number_text(c.saturation_N()) + " (" + saturation_mode_name(c.result.saturation_mode) + ")"
                            : "none";
      t.body.push_back({td(case_title(c) + (static_cast<int>(k) == st.primary_case ? " *" : "")),
                        td(controller_name(c.result.controller)), td(nodes_text(c.actuators())), td(sat),
                        td(fixed(c.objective(), 4), "num"), td(fixed(m, 3), "num"),
                        td(c.controlled() ? fixed(control_rate_pct(umax, m), 2) : "-", "num"),
                        td(c.controlled() ? fixed(rates.steady_pct, 2) : "-", "num"),
                        td(c.controlled() ? fixed(rates.rms_pct, 2) : "-", "num"),
                        td(fixed(c.result.peak_force_N(), 0), "num"), td(fixed(c.result.rms_force_N(), 0), "num"),
                        td(fixed(c.result.wall_time_s, 3), "num")});
    }
    t.notes.push_back("* the FMPC case the plots below show. Control rates of the node named: peak = max |u| over the "
                      "run (the paper's), steady = max |u| over the last " + std::to_string(kSteadyLoadPeriods) +
                      " load periods, RMS over the run. Result folders are listed under Run metadata.");
    for (const auto& c : st.cases)
      for (const std::string& note : run_notes(c)) t.notes.push_back(note);
    return s + collapsed("Show every run (" + std::to_string(st.cases.size()) + ")") + t.to_html() +
           "</details></section>\n";
  }

  std::string plant_part(const StructureReport& st, const std::string& base) {
    if (!st.plant_comparison) return "";
    std::string s = section_open(base + "-plant", "Does the controller work on the structure?", 2);
    s += "<p>" + escape_html(start_state_text(st)) + "</p>";
    if (st.model.loaded && st.plant_comparison->file.ok) {
      std::vector<StateModes> states;
      try {
        const Model model = load_model(st.model.file);
        for (PrestressMode m : {PrestressMode::AsGiven, st.plant_comparison->file.prestress})
          states.push_back(state_modes(model, m, kStateModes));
      } catch (const std::exception& e) {
        s += "<p class=\"warn\">No natural frequencies: " + escape_html(e.what()) + "</p>";
      }
      if (!states.empty()) {
        s += "<p>" + escape_html(state_modes_sentence(states, st.model.load_hz)) + "</p>";
        s += state_modes_table(states, st.model.load_hz, base + "-state-modes").to_html();
      }
    }
    s += plant_comparison_table(st, assets_.paper, base + "-plant-table").to_html();
    s += collapsed("Show the validity checks of these runs") +
         plant_validity_table(st, base + "-plant-validity").to_html() + "</details>";
    return s + "</section>\n";
  }

  // A block of the page the reader opens on demand (charts sized on opening).
  static std::string collapsed(const std::string& summary) {
    return "<details class=\"part\"><summary>" + escape_html(summary) + "</summary>";
  }

  // A run whose actuators are one of Table 5's policies (any order).
  bool in_table5(const CaseResult& c) const {
    std::vector<int> nodes = label_nodes(c.actuators());
    if (nodes.empty()) return false;
    std::sort(nodes.begin(), nodes.end());
    for (size_t r = 0; r < assets_.paper.table5.rows.size(); ++r) {
      std::vector<int> p = parse_node_list(assets_.paper.table5.text(r, "actuator_nodes"));
      std::sort(p.begin(), p.end());
      if (p == nodes) return true;
    }
    return false;
  }

  std::string histories_part(const StructureReport& st, const std::string& base) {
    int unc = st.uncontrolled_case();
    if (st.cases.empty()) return "";
    std::string s = section_open(base + "-histories", "Displacement and actuator force histories", 2) +
                    collapsed("Show the displacement and actuator force histories");
    std::vector<const CaseResult*> shown;
    std::vector<std::string> labels;
    if (unc >= 0) {
      shown.push_back(&st.cases[unc]);
      labels.push_back(case_title(st.cases[unc]));
    }
    if (st.primary_case >= 0) {
      shown.push_back(&st.cases[st.primary_case]);
      labels.push_back(case_title(st.cases[st.primary_case]));
    }
    const std::string sync = "time-" + st.key;
    s += "<div class=\"chart-grid\">";
    for (int node : st.plot_nodes) {
      ChartSpec c = displacement_chart(next_id("chart"), node, shown, labels, sync);
      if (c.series.empty()) continue;
      c.title = "Node " + std::to_string(node) + ": " + lower_first(list_in_words(labels));
      const bool figure4 = st.paper_role == kRoleStandardBeam || st.paper_role == kRoleClusteredBeam;
      s += chart(c, std::string(figure4 ? "Counterpart of the paper's Figure 4 (the nodes of Table 4). " : "") +
                        "Displacement of node " + std::to_string(node) + " in the observed direction.");
    }
    s += "</div>";
    if (st.primary_case >= 0) {
      ChartSpec f = actuator_force_chart(next_id("chart"), st.cases[st.primary_case], sync);
      if (!f.series.empty())
        s += chart(f, std::isfinite(st.cases[st.primary_case].saturation_N())
                          ? "Actuator forces along the actuator direction; dashed: the saturation limit."
                          : "Actuator forces along the actuator direction (no saturation limit set).");
    }
    // The paper's Figure 5: node 33 under each policy, by number of actuators.
    if (st.paper_role == kRoleStandardBeam || st.paper_role == kRoleClusteredBeam) {
      for (size_t count : {3u, 4u}) {
        std::vector<const CaseResult*> cs;
        std::vector<std::string> ls;
        if (unc >= 0) {
          cs.push_back(&st.cases[unc]);
          ls.push_back(case_title(st.cases[unc]));
        }
        for (const auto& c : st.cases)
          if (c.controlled() && c.result.actuators.size() == count && in_table5(c)) {
            cs.push_back(&c);
            ls.push_back(actuators_in_words(c.actuators()));
          }
        if (cs.size() < 2) continue;
        ChartSpec c = displacement_chart(next_id("chart"), 33, cs, ls, sync);
        if (c.series.empty()) continue;
        c.title = "Node 33 under every " + std::to_string(count) + "-actuator FMPC policy of Table 5";
        s += chart(c, "Counterpart of the paper's Figure 5: displacement of node 33 under each " + std::to_string(count) +
                          "-actuator policy of Table 5 (legend: the actuated nodes), against the uncontrolled run.");
      }
    }
    return s + "</details></section>\n";
  }

  std::string optimization_part(const StructureReport& st, const std::string& base) {
    if (st.optimizations.empty()) return "";
    std::string s = section_open(base + "-optimization", "Actuator placement search (AFSA)", 2);
    HtmlTable t;
    t.id = base + "-optimize-table";
    t.head.push_back({th("Method"), th("Actuators"), th("Fish N"), th("Generations"), th("Seed"), th("Best placement"),
                      th("Objective (m)"), th("Exhaustive optimum (m)"), th("Convergence generation"), th("Evaluations"),
                      th("Wall time (s)")});
    for (const auto& o : st.optimizations)
      t.body.push_back({td((o.afsa() ? std::string("AFSA") : std::string(search_method_name(o.method()))) +
                           (o.robust ? ", robust " + o.robust->criterion + " (objective: the criterion)" : "")),
                        td(std::to_string(o.actuator_count), "num"), td(o.fish() ? std::to_string(o.fish()) : "-", "num"),
                        td(o.generations() ? std::to_string(o.generations()) : "-", "num"),
                        td(o.settings.seed ? std::to_string(*o.settings.seed) : "-"), td(nodes_text(o.best())),
                        td(fixed(o.best_objective(), 4), "num"), td(fixed(exhaustive_for(st, o), 4), "num"),
                        td(std::to_string(o.result.convergence_step), "num"), td(std::to_string(o.evaluations()), "num"),
                        td(fixed(o.result.wall_time_s, 2), "num")});
    // A long list of searches (the tower's Table 10 seeds) opens on demand.
    s += t.body.size() > 3 ? collapsed("Show every search (" + std::to_string(t.body.size()) + ")") + t.to_html() +
                                 "</details>"
                           : t.to_html();
    int k = 0;
    for (const auto& o : st.optimizations)
      if (has_baselines(o))
        s += "<p>" + escape_html(baselines_sentence(o)) + "</p>" + collapsed("Show the search against its baselines") +
             baselines_table(o, base + "-baselines-" + std::to_string(++k)).to_html() + "</details>";
    s += collapsed("Show the convergence of each search") + "<div class=\"chart-grid\">";
    bool explained = false;
    for (const auto& group : seed_groups(st.optimizations)) {
      const OptimizeResult& o = *group.front();
      if (o.history.empty() || o.method() == SearchMethod::Exhaustive) continue;
      ChartSpec c = convergence_chart(next_id("chart"), group, exhaustive_for(st, o));
      const bool figure7 = o.afsa() && o.actuator_count == 4 && o.fish() == 180 && o.generations() == 150;
      std::string caption = figure7 ? "Counterpart of the paper's Figure 7 (N = 180 fish, MaxGen = 150). " : "";
      if (!explained)  // said once per structure
        caption += "Best eq. 40 objective found by generation (over several seeds: the median, dashed the lowest and "
                   "highest seed); red dashed: the optimum over every placement, when enumerated.";
      explained = true;
      s += chart(c, caption);
    }
    s += "</div></details>";
    const std::string certificates = certificate_table_html(st.optimizations, base + "-certificate-table");
    if (!certificates.empty()) {
      const std::string findings = certificate_findings(st.optimizations);
      if (!findings.empty()) s += "<p>" + escape_html(findings) + "</p>";
      s += collapsed("Show the certificates against a bound") + certificates + "</details>";
    }
    return s + "</section>\n";
  }

  // Placements rated over scenarios of the model's uncertainty (optimize
  // --robust): the sets on the test scenarios, one part per robust search.
  std::string robust_part(const StructureReport& st, const std::string& base) {
    std::string s;
    int k = 0;
    for (const auto& o : st.optimizations) {
      if (!o.robust) continue;
      const std::string id = base + "-robust-" + std::to_string(++k);
      s += section_open(id, "Robust placement (" + o.robust->criterion + ", " + std::to_string(o.actuator_count) +
                                " actuators)", 2);
      s += robust_figure_html(*o.robust);
      s += collapsed("Show the sets on the test scenarios as a table") + robust_table_html(*o.robust, id + "-table") +
           "</details>";
      s += "</section>\n";
    }
    return s;
  }

  // The paper's Figures 8 (the AFSA stages) and 9 (displacement against the
  // actuator forces) on our tower's runs.
  std::string paper_figures_part(const StructureReport& st, const std::string& base) {
    const Figure8Stages f8 = figure8_stages(st, assets_.paper);
    const int primary = st.primary_case;
    if (f8.ours.empty() && f8.paper.empty() && primary < 0) return "";
    std::string s = section_open(base + "-figures-8-9", "The paper's Figures 8 and 9 on our model", 2);
    s += collapsed("Show Figures 8 and 9 on our model") + "<div class=\"chart-grid\">";
    const std::string node = std::to_string(f8.node);
    if (f8.search) {
      ChartSpec c = figure8_chart(next_id("chart"), st, f8.ours, f8.node,
                                  "Node " + node + ": our AFSA bulletin at the paper's generations");
      if (!c.series.empty())
        s += chart(c, "Counterpart of the paper's Figure 8 with our search (" + search_title(*f8.search) +
                          "): the best placement at each generation the paper shows, run with FMPC. " +
                          figure8_note(st, f8.ours, f8.node, "Ours"));
    }
    ChartSpec p = figure8_chart(next_id("chart"), st, f8.paper, f8.node,
                                "Node " + node + ": the paper's AFSA bulletin, run on our model");
    if (!p.series.empty())
      s += chart(p, "The placements the paper's AFSA run held at those generations (section 5.2), run with FMPC on "
                    "our model. " + figure8_note(st, f8.paper, f8.node, "The paper's placements"));
    if (primary >= 0)
      for (int n : figure9_nodes(assets_.paper)) {
        ChartSpec c = displacement_force_chart(next_id("chart"), st.cases[primary], n);
        if (!c.series.empty()) s += chart(c, figure9_caption(st.cases[primary], n));
      }
    s += "</div></details>";
    return s + "</section>\n";
  }

  // The certified optimum for o's actuator count: from o itself or from
  // another search of the same structure and count that enumerated every
  // placement (same model, same eq. 40 objective).
  static double exhaustive_for(const StructureReport& st, const OptimizeResult& o) {
    if (std::isfinite(o.exhaustive_optimum())) return o.exhaustive_optimum();
    if (o.robust) return kNaN;  // a criterion over scenarios: no other search's optimum is its
    for (const auto& e : st.optimizations) {
      if (e.actuator_count != o.actuator_count || e.robust) continue;
      if (std::isfinite(e.exhaustive_optimum())) return e.exhaustive_optimum();
      if (e.method() == SearchMethod::Exhaustive) return e.best_objective();
    }
    return kNaN;
  }

  bool linked() const { return options_.frames == BuildOptions::Frames::Link; }

  const CaseResult* case_in_folder(const StructureReport& st, const std::string& folder) const {
    for (const auto& c : st.cases)
      if (fs::path(c.dir).filename() == folder) return &c;
    return nullptr;
  }

  // "Uncontrolled (left) and FMPC, actuators at nodes 28, 31, 32, 33 (right)".
  std::string frames_heading(const StructureReport& st, const FrameSet& f) const {
    std::vector<std::string> titles;
    for (const auto& folder : f.case_dirs) {
      const CaseResult* c = case_in_folder(st, folder);
      if (!c) return f.title;
      titles.push_back(case_title(*c));
    }
    return titles.empty() ? f.title : side_by_side_title(titles);
  }

  // Frames per simulated second of a sequence: given, or from its times.
  static double sequence_fps(const FrameSet& f) {
    if (f.fps > 0.0) return f.fps;
    const size_t n = f.files.size();
    const double span = n > 1 ? f.time_of(n - 1) - f.time_of(0) : 0.0;
    return span > 0.0 ? static_cast<double>(n - 1) / span : 1.0;
  }

  std::string key_frames(const FrameSet& f, const std::string& heading) {
    const int n = static_cast<int>(f.files.size());
    const int keys = std::min(options_.key_frames, n);
    std::vector<int> picked;
    for (int k = 0; k < keys; ++k)
      picked.push_back(keys > 1 ? static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (keys - 1))) : 0);
    std::vector<std::string> files;
    for (int i : picked) files.push_back(f.files[i]);
    std::vector<EmbeddedImage> images;
    if (!linked()) images = embed_pngs_as_webp(files, options_.key_frame_encoding, encode_threads());
    std::string s = "<div class=\"key-frames\">";
    for (size_t k = 0; k < picked.size(); ++k) {
      const std::string t = fixed(f.time_of(picked[k]), 2);
      const std::string src = linked() ? relative_url(files[k], options_.report_dir) : images[k].uri;
      const std::string size = linked() ? std::string()
                                        : " width=\"" + std::to_string(images[k].width) + "\" height=\"" +
                                              std::to_string(images[k].height) + "\"";
      s += "<figure class=\"key-frame\"><img alt=\"" + escape_html(heading) + " at t = " + t + " s\" src=\"" +
           escape_html(src) + "\"" + size + "><figcaption>t = " + t + " s</figcaption></figure>";
    }
    return s + "</div>";
  }

  int encode_threads() const {
    return options_.threads > 0 ? options_.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  }

  std::string frames_part(const StructureReport& st, const std::string& base) {
    if (st.animations.empty()) return "";
    std::string s = section_open(base + "-frames", "Rendered frames", 2) + collapsed("Show the key frames and players");
    for (const FrameSet& f : st.animations) {
      const int n = static_cast<int>(f.files.size());
      const std::string heading = frames_heading(st, f);
      s += "<h4>" + escape_html(heading) + "</h4>";
      s += key_frames(f, heading);
      // The player: every frame (an even subset only past max_player_frames).
      const int m = std::min(n, options_.max_player_frames);
      nlohmann::json times = nlohmann::json::array();
      PlayerSequence pending;
      pending.id = next_id("player");
      nlohmann::json frames = nlohmann::json::array();
      for (int k = 0; k < m; ++k) {
        int i = m > 1 ? static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (m - 1))) : 0;
        times.push_back(round_display(f.time_of(i)));
        if (linked()) frames.push_back(relative_url(f.files[i], options_.report_dir));
        else pending.files.push_back(f.files[i]);
      }
      const double fps = sequence_fps(f) * (m > 1 && n > 1 ? static_cast<double>(m - 1) / (n - 1) : 1.0);
      const std::string id = pending.id;
      data_["players"][id] = {{"frames", frames}, {"times", times}, {"fps", fps}, {"sync", "time-" + st.key}};
      if (!linked()) pending_.push_back(std::move(pending));
      s += player_html(id, heading, m, fps, n > m);
    }
    return s + "</details></section>\n";
  }
  // The interactive 3-D view: every case with full node histories.
  std::string view3d_part(const StructureReport& st, const std::string& base) {
    if (st.cases.empty() || !st.model.loaded) return "";
    std::vector<View3dCase> cases;
    for (const auto& c : st.cases)
      if (c.history && c.history->rows() > 0) cases.push_back({&c, case_title(c)});
    if (cases.empty()) return "";
    nlohmann::json view;
    FrameRate rate;
    try {
      const Model model = load_model(st.model.file);
      std::vector<const CaseResult*> key;
      const int unc = st.uncontrolled_case();
      if (unc >= 0) key.push_back(&st.cases[unc]);
      if (st.primary_case >= 0) key.push_back(&st.cases[st.primary_case]);
      rate = structure_frame_rate(model, key);
      view = view3d_json(model, cases, rate, "time-" + st.key);
    } catch (const std::exception& e) {
      return section_open(base + "-view3d", "Interactive 3-D view", 2) + "<p class=\"warn\">No 3-D view: " +
             escape_html(e.what()) + "</p></section>\n";
    }
    const std::string id = next_id("view3d");
    data_["views"][id] = view;
    int selected = 0;
    std::vector<std::string> titles;
    for (size_t k = 0; k < cases.size(); ++k) {
      titles.push_back(cases[k].title);
      if (cases[k].result - &st.cases[0] == st.primary_case) selected = static_cast<int>(k);
    }
    return section_open(base + "-view3d", "Interactive 3-D view", 2) +
           view3d_html(id, st.title, titles, selected, view["scale"].get<double>(), rate) + "</section>\n";
  }

  // The controlled gaps: the headline rate under the choices the paper
  // leaves open, one changed at a time (reports/sensitivity.hpp).
  std::string sensitivity_part() {
    if (!has_sensitivity(in_)) return "";
    std::string s = section_open("sensitivity", "What the controlled rate depends on", 2);
    s += "<p>The paper does not give every setting of its controller and plant. Each of these runs changes one of "
         "them from the study's and repeats the paper's FMPC case on the linear model:</p><ul>";
    for (const auto& line : sensitivity_sentences(in_, assets_.paper)) s += "<li>" + escape_html(line) + "</li>";
    s += "</ul><div class=\"chart-grid\">";
    bool first = true;
    for (const char* parameter : {"prediction_horizon", "damping_ratio"}) {
      ChartSpec c = sensitivity_chart(next_id("chart"), in_, assets_.paper, parameter);
      if (c.series.empty()) continue;
      s += chart(c, first ? "Peak control rate of each structure's headline node; the other settings as the study's."
                          : "");
      first = false;
    }
    s += "</div>" + sensitivity_table(in_, assets_.paper, "sensitivity-table").to_html();
    return s + "</section>\n";
  }

  std::string paper_tables() {
    std::string s = section_open("paper-tables", "The paper's tables beside ours", 1);
    s += "<p>Each table is headed with the paper's table number; for every quantity the paper's value, ours and the "
         "difference (ours - paper). The paper gives no node coordinates, so our structures are reconstructions "
         "(see each model's provenance): differences measure the reconstruction as much as the method.</p>";
    const std::vector<ReconstructionGap>& gaps = this->gaps();
    s += section_open("reconstruction-gap", "What the gaps come from", 2);
    s += reconstruction_gap_table(gaps, "reconstruction-gap-table").to_html();
    s += gaps_html(gaps, {kRoleStandardBeam, kRoleClusteredBeam, kRoleTower}, true) + "</section>\n";
    s += sensitivity_part();
    const HtmlTable tables[] = {table4(in_, assets_.paper), table5(in_, assets_.paper), table8(in_, assets_.paper),
                                table10(in_, assets_.paper), table11(in_, assets_.paper)};
    const char* ids[] = {"table-4", "table-5", "table-8", "table-10", "table-11"};
    const char* titles[] = {"Table 4: beams, max displacement per node", "Table 5: beams, actuator policies",
                            "Table 8: tower layers", "Table 10: AFSA runs", "Table 11: actuator count"};
    for (int i = 0; i < 5; ++i) {
      s += section_open(ids[i], titles[i], 2) + tables[i].to_html();
      if (i != 3)  // the gaps are explained once, above
        s += "<p class=\"note\">Why our displacements differ from the paper's: <a href=\"#reconstruction-gap\">What "
             "the gaps come from</a>.</p>";
      if (i == 3) s += objective_gap_html();
      if (i == 4)
        s += chart(control_rate_chart(next_id("chart"), in_, assets_.paper),
                   "Control rate of nodes 15, 13 and 18 with the best placement per actuator count; dashed: the paper.");
      s += "</section>\n";
    }
    return s + "</section>\n";
  }

  // The gap sentences of the listed roles (with the beams against each
  // other when asked), under a paper table.
  static std::string gaps_html(const std::vector<ReconstructionGap>& gaps, const std::vector<std::string>& roles,
                               bool with_beams) {
    std::string s;
    for (const auto& g : gaps)
      if (std::find(roles.begin(), roles.end(), g.role) != roles.end())
        s += "<p class=\"gap\" data-gap=\"" + escape_html(g.role) + "\">" + escape_html(gap_sentence(g)) + "</p>";
    const std::string b = with_beams ? beams_sentence(gaps) : std::string();
    if (!b.empty()) s += "<p class=\"gap\" data-gap=\"beams\">" + escape_html(b) + "</p>";
    return s;
  }

  // Table 10's objective against the paper's, beside the tower's
  // uncontrolled peak ratio (eq. 40 adds every observed node's peak and mean).
  std::string objective_gap_html() const {
    const StructureReport* tower = in_.by_role(kRoleTower);
    if (!tower) return "";
    const Headline h = headline(*tower, assets_.paper);
    if (h.rows.size() < 6) return "";
    const HeadlineRow& objective = h.rows.back();
    const HeadlineRow& peak = h.rows.front();
    if (!std::isfinite(objective.ours) || !std::isfinite(objective.paper)) return "";
    return "<p class=\"gap\" data-gap=\"objective\">" +
           escape_html("Our best eq. 40 objective is " + fixed(objective.ours / objective.paper, 2) +
                       " times the paper's best; our uncontrolled top node moves " + fixed(peak.ours / peak.paper, 2) +
                       " times as far as the paper's. Eq. 40 adds every observed node's peak and mean displacement "
                       "over the run, so it scales with the structure's flexibility (What the gaps come from) and "
                       "with the run's length.") +
           "</p>";
  }

  inline static const std::set<std::string> kReproducibilityKeys = {"build", "date", "command", "models", "version"};

  // What the study was made with and how to make it again (study.json's
  // metadata, written by `tensegrity paper`); each model's SHA-256 checked
  // against the file as it is now.
  std::string reproducibility_html() const {
    const auto& m = in_.metadata;
    if (!m.contains("command") && !m.contains("build") && !m.contains("models")) return "";
    HtmlTable t;
    t.id = "reproducibility";
    t.caption = "Reproducibility";
    t.head.push_back({th("Item"), th("Value")});
    auto text = [](const nlohmann::json& j, const char* key) {
      return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
    };
    const std::string version = text(m, "version");
    if (!version.empty()) t.body.push_back({th("tensegrity version"), td(version)});
    if (m.contains("build") && m["build"].is_object()) {
      const auto& b = m["build"];
      const bool dirty = b.value("dirty", false);
      t.body.push_back({th("Commit"), td(text(b, "commit") + (dirty ? " (with uncommitted changes)" : ""), "mono")});
      for (const auto& [key, name] : {std::pair<const char*, const char*>{"eigen", "Eigen"}, {"ceres", "Ceres"},
                                      {"mesa", "Mesa"}}) {
        const std::string v = text(b, key);
        t.body.push_back({th(name), td(v.empty() ? "not built with it" : v)});
      }
    }
    if (!text(m, "date").empty()) t.body.push_back({th("Date (UTC)"), td(text(m, "date"))});
    if (!text(m, "command").empty()) t.body.push_back({th("Command line"), td(text(m, "command"), "mono")});
    if (m.contains("models") && m["models"].is_object())
      for (auto it = m["models"].begin(); it != m["models"].end(); ++it) {
        const std::string file = text(it.value(), "file"), recorded = text(it.value(), "sha256");
        std::string now;
        for (const auto& st : in_.structures)
          if (st.key == it.key() || st.dir.ends_with("/" + it.key()))
            if (!st.model.file.empty() && fs::exists(st.model.file)) now = sha256_hex(read_text_file(st.model.file));
        const std::string check = now.empty() ? "" : (now == recorded ? " (the file now: the same)" : " (the file now differs: " + now + ")");
        t.body.push_back({th("Model " + it.key() + ": " + file + ", SHA-256"), td(recorded + check, now.empty() || now == recorded ? "mono" : "mono warn")});
      }
    // Collapsed like the other metadata, its gist in the summary line.
    std::string gist;
    if (m.contains("build") && m["build"].is_object() && !text(m["build"], "commit").empty())
      gist = "commit " + text(m["build"], "commit").substr(0, 12);
    if (!text(m, "date").empty()) gist += (gist.empty() ? "" : ", ") + text(m, "date");
    return "<details class=\"metadata\"><summary>Reproducibility" + (gist.empty() ? "" : " (" + escape_html(gist) + ")") +
           ": versions, command line, model hashes</summary>" + t.to_html() + "</details>";
  }

  std::string glossary() {
    std::string s = section_open("glossary", "Glossary", 1) + collapsed("Show the paper's and the report's terms") +
                    "<dl class=\"glossary\">";
    for (const auto& [term, meaning] : paper_glossary())
      s += "<dt>" + escape_html(term) + "</dt><dd>" + escape_html(meaning) + "</dd>";
    return s + "</dl></details></section>\n";
  }

  std::string metadata() {
    std::string s = section_open("metadata", "Run metadata", 1);
    const auto& m = in_.metadata;
    if (m.empty()) s += "<p>No run metadata (a report of separate runs; each run's settings are in its files).</p>";
    s += reproducibility_html();
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (kReproducibilityKeys.count(it.key())) continue;
      if (it.key() == "timings_s" && it.value().is_object()) {
        HtmlTable t;
        t.id = "timings";
        t.caption = "Time per stage";
        t.head.push_back({th("Stage"), th("Wall time (s)")});
        double total = 0.0;
        for (auto st = it.value().begin(); st != it.value().end(); ++st) {
          double v = st.value().is_number() ? st.value().get<double>() : kNaN;
          if (std::isfinite(v)) total += v;
          t.body.push_back({td(st.key()), td(fixed(v, 2), "num")});
        }
        t.body.push_back({td("total"), td(fixed(total, 2), "num")});
        s += "<details class=\"metadata\"><summary>Time per stage (total " + fixed(total, 1) + " s)</summary>" +
             t.to_html() + "</details>";
      } else {
        s += "<details class=\"metadata\"><summary>" + escape_html(it.key()) + "</summary>" + json_html(it.value()) +
             "</details>";
      }
    }
    s += "<details class=\"metadata\"><summary>Result folders</summary><ul class=\"dirs\">";
    for (const auto& st : in_.structures) {
      for (const auto& c : st.cases) s += "<li><code>" + escape_html(c.dir) + "</code></li>";
      for (const auto& o : st.optimizations) s += "<li><code>" + escape_html(o.dir) + "</code></li>";
    }
    s += "</ul></details><h4>This file</h4><!--report-size-->";
    return s + "</section>\n";
  }

  std::optional<std::vector<ReconstructionGap>> gaps_;
  std::vector<PlayerSequence> pending_;
  std::vector<std::string> notes_;

  struct TocEntry {
    std::string id, title;
    int level;
  };
  const ReportInput& in_;
  const ReportAssets& assets_;
  const BuildOptions& options_;
  nlohmann::json data_;
  std::vector<TocEntry> toc_;
  int counter_ = 0;
};

}  // namespace

BuiltReport build_report(const ReportInput& in, const ReportAssets& assets, const BuildOptions& options) {
  Page page(in, assets, options);
  return page.build();
}

std::string build_report_html(const ReportInput& in, const ReportAssets& assets, const BuildOptions& options) {
  return build_report(in, assets, options).html;
}

BuiltReport write_report(const ReportInput& in, const ReportAssets& assets, const std::string& path,
                         const BuildOptions& options) {
  BuildOptions o = options;
  o.report_dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path().string() : ".";
  BuiltReport built = build_report(in, assets, o);
  write_file_atomically(path, built.html);
  return built;
}

}  // namespace tensegrity::reports
