// `tensegrity paper --out out/paper [--quick]`: the paper's whole study in one
// command. For each bundled structure: the checks, the uncontrolled run, FMPC
// with the paper's actuator sets (Tables 4 and 5 for the beams) and, for the
// tower, AFSA-optimized placements (Figure 7 with the exhaustive optimum,
// Tables 8, 10 and 11); frames of the key cases; then out/paper/report.html.
//
// Runs in-process on the libraries (closed loop, placement search, result
// and optimize files, renderer, report builder), never through the CLI. Every
// run is written as the files `tensegrity simulate` / `optimize` write, plus
// study.json, so that `tensegrity report out/paper --model models` rebuilds the same report.
#include "app/build_info.hpp"
#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "app/options.hpp"
#include "app/output_style.hpp"
#include "app/progress.hpp"
#include "reports/collect.hpp"
#include "reports/html.hpp"
#include "reports/headline.hpp"
#include "reports/paper_comparison.hpp"
#include "reports/plant_comparison.hpp"
#include "reports/report_builder.hpp"
#include "reports/result_reader.hpp"
#include "reports/view3d.hpp"
#include "solver/control/case_run.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/control/case_record.hpp"
#include "solver/io/file_names.hpp"
#include "solver/io/result_files.hpp"
#include "solver/io/check_file.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/io/output_folder.hpp"
#include "solver/placement/search_summary.hpp"
#include "solver/io/study_file.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "solver/mechanics/prestress_state.hpp"
#include "solver/mechanics/run_checks.hpp"
#include "solver/model/model.hpp"
#include "solver/placement/afsa.hpp"
#include "solver/model/limits.hpp"
#include "solver/placement/placement_search.hpp"
#include "solver/study/study.hpp"
#include "solver/uncertainty/robust_summary.hpp"
#ifdef TENSEGRITY_HAVE_RENDER
#include "render/motion.hpp"
#include "render/render_job.hpp"
#endif

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <set>
#include <thread>

namespace fs = std::filesystem;

namespace tensegrity::app {

namespace {
// "2026-12-21T17:05:38Z".
std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}
}  // namespace
namespace {

using namespace tensegrity::placement;
using Clock = std::chrono::steady_clock;

struct PaperOptions {
  std::string out = "out/paper";
  bool quick = false;
  bool render = true;
  bool certify_beams = false;  // also enumerate the beams' C(30, 4) placements
  int threads = 0;
  std::uint64_t seed = 1;
  // Relative to the working folder, like every path the user gives: the
  // output files name the models by it (never by a build-time path).
  std::string models_dir = "models";
  OutputStyle output;
};

// What the study runs. The default follows the paper (section 5); --quick
// shortens the runs and the searches so that the whole pipeline is exercised
// in well under a minute.
struct StudyPlan {
  double end_time_s = 30.0;             // the paper's 0 to 30 s
  AfsaOptions figure7;                  // 4 actuators, the paper's N = 180, MaxGen = 150
  bool certify_figure7 = true;          // exhaustive optimum over all C(24, 4) placements
  bool certify_beams = false;           // the same for the beams' searches (C(30, 4) = 27,405)
  std::vector<std::pair<int, int>> table10;  // (fish, generations)
  int table10_seeds = 3;                // seeds per Table 10 case: figure7.seed, +1, ...
  AfsaOptions table11;                  // 3..7 actuators, the paper's 50 fish, 100 generations
  AfsaOptions beams;                    // the beams' 4 actuators: the paper's smallest setting, 30 x 30 (Table 10)
  // The tower's robust placement (docs/afsa.md "Robust placement"): training
  // and test scenarios drawn from the model's uncertainty block. Fewer than
  // the block's own 100 and 200 (`optimize --robust` on the model runs those):
  // every placement the search rates costs one closed loop per training
  // scenario, and 40 keep the stage under 10 s on two cores.
  int robust_scenarios = 40, robust_test_scenarios = 100;
  // Frame size: 720p keeps the overlay's text legible in the report's key
  // frames. The frame rate is computed per structure from its runs
  // (reports/motion_rate.hpp: 8 frames per period of the fastest visible motion).
  int width = 1280, height = 720;
};

StudyPlan make_plan(const PaperOptions& o, const reports::PaperTables& paper) {
  StudyPlan p;
  p.certify_beams = o.certify_beams;
  p.figure7.seed = p.table11.seed = o.seed;
  p.figure7.threads = p.table11.threads = o.threads;
  p.table11.fish = 50;
  p.table11.generations = 100;
  p.beams = p.table11;
  p.beams.fish = 30;
  p.beams.generations = 30;
  for (size_t r = 0; r < paper.table10.rows.size(); ++r)
    p.table10.push_back({static_cast<int>(paper.table10.number(r, "fish")),
                         static_cast<int>(paper.table10.number(r, "total_iterations"))});
  if (o.quick) {
    p.end_time_s = 6.0;
    p.figure7.fish = 20;
    p.figure7.generations = 12;
    p.table10 = {p.table10.front()};  // the paper's first case, 30 fish x 30 generations
    p.table11.fish = 12;
    p.table11.generations = 8;
    p.beams = p.table11;
    p.robust_scenarios = 16;
    p.robust_test_scenarios = 32;
    p.width = 640;
    p.height = 360;
  }
  return p;
}

// Progress on stderr: one line per step with the time since the start
// (none with --quiet).
class Log {
 public:
  explicit Log(bool quiet) : quiet_(quiet), t0_(Clock::now()) {}
  void operator()(const std::string& line) const {
    if (quiet_) return;
    std::fprintf(stderr, "paper [%6.1f s] %s\n", seconds(), line.c_str());
    std::fflush(stderr);
  }
  bool quiet() const { return quiet_; }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  bool quiet_;
  Clock::time_point t0_;
};

// Stage timings for the report's metadata.
class Timings {
 public:
  template <class F>
  void run(const std::string& stage, F&& f) {
    const auto t = Clock::now();
    f();
    json_[stage] = json_.value(stage, 0.0) + std::chrono::duration<double>(Clock::now() - t).count();
  }
  const nlohmann::json& json() const { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// "fmpc_n28_n31_n32_n33": a case's folder from its actuator labels.
std::string case_folder(const std::vector<std::string>& labels) {
  if (labels.empty()) return "uncontrolled";
  std::string s = "fmpc";
  for (const auto& l : labels) s += "_" + l;
  return s;
}

// One model with its control problem, built once and shared by its runs.
struct Structure {
  std::string key, role, model_path;
  std::unique_ptr<ControlProblem> problem;  // on the model's analysis.prestress state
  PrestressRecord prestress;                // its result.json block, as `simulate` writes it
  double setup_s = 0.0;
  const Model& model() const { return problem->model(); }
  fs::path dir;
  std::string primary;               // folder name of the case the plots show
  std::vector<int> plot_nodes;
  std::vector<std::string> key_cases;  // folders rendered side by side
  std::vector<std::string> cases, optimizations;  // folders written, in order
  const Log* log = nullptr;
  ActuatorSet afsa_best;             // the best 4-actuator placement AFSA found (linear model)
};

ActuatorSet nodal_actuators(const Model& model, const std::vector<int>& ids) {
  ActuatorSet set;
  for (int id : ids) set.push_back(Actuator{ActuatorKind::NodalForce, model.node_index(id), model.control.actuator_direction});
  return set;
}

// A simulate run written exactly as `tensegrity simulate` writes it
// (docs/result-format.md): result.json + history.csv.
// A placement already run (several searches or paper sets may name it) is
// not run again.
std::string write_case(Structure& s, const ActuatorSet& actuators) {
  const std::string planned = case_folder(actuator_labels(s.model(), actuators));
  if (std::find(s.cases.begin(), s.cases.end(), planned) != s.cases.end()) return planned;
  const CaseRun run = run_case(*s.problem, actuators, case_options(s.model()));
  CaseInfo info;
  info.model_path = s.model_path;
  info.setup_s = s.setup_s;
  info.prestress = s.prestress;
  const SimulationRecord rec = record_case(*s.problem, run, info);
  const std::string folder = case_folder(rec.history.actuator_labels);
  write_simulation((s.dir / folder).string(), rec);
  s.cases.push_back(folder);
  if (s.log) (*s.log)(s.key + ": case " + std::to_string(s.cases.size()) + " " + folder + " (objective " +
                      std::to_string(rec.result.objective) + ")");
  return folder;
}

// Every node id the study uses on a structure of `role`, with what it is
// for: the paper's actuator sets (Tables 4, 5, 11 and Figure 8) and plotted
// nodes (Tables 4 and 8).
std::vector<std::pair<int, std::string>> study_nodes(const std::string& role, const reports::PaperTables& paper) {
  std::vector<std::pair<int, std::string>> nodes;
  const auto actuators = [&](const std::vector<int>& ids, const std::string& what) {
    for (int id : ids) nodes.push_back({id, "an actuator of " + what});
  };
  const auto plotted = [&](const reports::CsvTable& t, const std::string& what) {
    for (size_t r = 0; r < t.rows.size(); ++r) nodes.push_back({static_cast<int>(t.number(r, "node")), "plotted in " + what});
  };
  if (role == reports::kRoleTower) {
    for (const auto* t : {&paper.table11, &paper.figure8})
      for (size_t r = 0; r < t->rows.size(); ++r)
        actuators(reports::parse_node_list(t->text(r, "actuator_nodes")),
                  t == &paper.table11 ? "the paper's Table 11" : "the paper's Figure 8");
    plotted(paper.table8, "the paper's Table 8");
  } else {
    actuators(reports::table4_actuators(), "the paper's Table 4");
    for (size_t r = 0; r < paper.table5.rows.size(); ++r)
      actuators(reports::parse_node_list(paper.table5.text(r, "actuator_nodes")), "the paper's Table 5");
    plotted(paper.table4, "the paper's Table 4");
  }
  return nodes;
}

// What the study needs of a structure, checked before any run with a located
// message (a structure other than the paper's, given in --models DIR, used to
// end in "internal error: unknown node id 28" minutes later): its kind
// (clustered cables for the clustered beam and the tower, none for the
// standard beam), every node id the study names (present, free, able to
// carry a force along the actuator direction when it is an actuator), enough
// candidates for the searches, and stability under the prestress, refused as
// `simulate` refuses a mechanism.
void check_study_structure(const Model& model, const std::string& role, const reports::PaperTables& paper) {
  const std::string place = "(paper study: " + role + ")";
  const bool clustered = model.clustered_count() > 0;
  if (role == reports::kRoleStandardBeam && clustered)
    throw ModelError(model.file, place, "the standard beam has no clustered cables, this model has " +
                                            std::to_string(model.clustered_count()));
  if (role != reports::kRoleStandardBeam && !clustered)
    throw ModelError(model.file, place, "the study's " + role + " is a clustered structure; this model has no clustered cables");
  for (const auto& [id, what] : study_nodes(role, paper)) {
    const auto it = model.index_of_id.find(id);
    if (it == model.index_of_id.end())
      throw ModelError(model.file, place, "node " + std::to_string(id) + " (" + what + ") is not in the model");
    if (!model.is_free_node(it->second))
      throw ModelError(model.file, place, "node " + std::to_string(id) + " (" + what + ") is fixed");
    const Eigen::Vector3d& d = model.control.actuator_direction;
    double free_part = 0.0;
    for (int a = 0; a < 3; ++a) free_part += model.fixed[it->second][a] ? 0.0 : d[a] * d[a];
    if (what.rfind("an actuator", 0) == 0 && free_part < 1e-12)
      throw ModelError(model.file, place,
                       "node " + std::to_string(id) + " (" + what + ") cannot move along the actuator direction");
  }
  size_t most = 4;  // the searches' actuator counts
  if (role == reports::kRoleTower)
    for (size_t r = 0; r < paper.table11.rows.size(); ++r)
      most = std::max(most, static_cast<size_t>(paper.table11.number(r, "actuator_count")));
  if (model.control.candidates.size() < most)
    throw ModelError(model.file, model.version >= 2 ? "control.candidates" : "control.candidate_nodes",
                     std::to_string(model.control.candidates.size()) + " actuator candidates; the study searches " +
                         std::to_string(most) + "-actuator placements");
  require_free_dof(model);
  refuse_mechanism(model, given_prestress(model), "");
}

std::unique_ptr<Structure> load_structure(const PaperOptions& o, const StudyPlan& plan, const std::string& file,
                                          const std::string& key, const std::string& role,
                                          const reports::PaperTables& paper) {
  const std::string path = (fs::path(o.models_dir) / file).lexically_normal().string();
  Model model = load_model_warning(path);
  model.analysis.end_time = plan.end_time_s;
  check_study_structure(model, role, paper);
  auto owned = std::make_unique<Structure>();
  Structure& s = *owned;
  s.key = key;
  s.role = role;
  s.model_path = path;
  s.dir = fs::path(o.out) / key;
  const auto t = Clock::now();
  // The state the model's analysis.prestress names, as `simulate` forms it
  // (the bundled models give their prestress as-given).
  const PrestressState state = prestress_state(model, model.analysis.prestress);
  s.prestress = prestress_record(state);
  s.problem = std::make_unique<ControlProblem>(state.model, problem_options(state.model));
  s.setup_s = std::chrono::duration<double>(Clock::now() - t).count();
  return owned;
}

void write_check(const Structure& s) {
  fs::create_directories(s.dir);
  CheckReportOptions co;
  co.model_path = s.model_path;
  co.form_finding = false;  // the report does not show it; `check` has it
  write_check_file((s.dir / kCheckFile).string(), check_model(s.model(), co));
}

// Beams (section 5.1): uncontrolled, FMPC at 28 31 32 33 (Table 4, Figure 4)
// and the twelve policies of Table 5 (Figure 5).
void run_beam(Structure& s, const reports::PaperTables& paper, const Log& log) {
  write_case(s, {});
  const std::vector<int> main = reports::table4_actuators();
  s.primary = write_case(s, nodal_actuators(s.model(), main));
  s.key_cases = {"uncontrolled", s.primary};
  for (size_t r = 0; r < paper.table4.rows.size(); ++r)
    s.plot_nodes.push_back(static_cast<int>(paper.table4.number(r, "node")));
  int n = 0;
  std::set<std::string> done{s.primary};
  for (size_t r = 0; r < paper.table5.rows.size(); ++r) {
    const std::vector<int> set = reports::parse_node_list(paper.table5.text(r, "actuator_nodes"));
    if (set.empty()) continue;
    const ActuatorSet actuators = nodal_actuators(s.model(), set);
    if (!done.insert(case_folder(actuator_labels(s.model(), actuators))).second) continue;  // each set once per beam
    write_case(s, actuators);
    ++n;
  }
  log(s.model().name + ": " + std::to_string(n + 2) + " simulate runs written");
}

nlohmann::json afsa_settings_json(const AfsaOptions& a) {
  return {{"threads", a.threads},       {"fish", a.fish},   {"generations", a.generations},
          {"try_number", a.try_number}, {"step", a.step},   {"delta", a.delta},
          {"visual", a.visual},         {"congestion", afsa_congestion_name(a.congestion)},
          {"move_units", afsa_move_units_name(a.move_units)}, {"stall_generations", a.stall_generations},
          {"seed", a.seed}};
}

// A search's settings as `optimize` writes them (docs/optimize-format.md):
// with the FMPC settings and the prestress its objective was computed with.
SearchSettings afsa_search_settings(const AfsaOptions& a, double setup_s, const Model& model) {
  SearchSettings s;
  s.threads = a.threads;
  s.afsa = afsa_settings(a);
  s.seed = a.seed;
  s.plant_setup_s = setup_s;
  const ProblemOptions po = problem_options(model);
  s.input_timing = po.fmpc.timing;
  s.prediction_horizon = po.fmpc.prediction_horizon;
  s.control_horizon = po.fmpc.control_horizon;
  s.prestress = PrestressMode::AsGiven;
  return s;
}

// Baselines at an AFSA search's budget: uniform random placements and
// greedy-swap (greedy, then one-in-one-out swaps), each allowed as many
// distinct placements as the search evaluated, on the search's own store of
// objectives (so a placement computed once is not computed again).
std::vector<SearchResult> budget_baselines(int n, int count, EvaluationCache& shared, const SearchResult& afsa,
                                           const AfsaOptions& a) {
  std::vector<SearchResult> out;
  const long budget = std::min<long>(afsa.evaluations, static_cast<long>(binomial(n, count)));
  RandomOptions r;
  r.evaluations = budget;
  r.seed = a.seed;
  r.threads = a.threads;
  EvaluationCache random_cache([&shared](const Placement& x) { return shared(x); });
  out.push_back(random_search(n, count, random_cache, r));
  if (budget >= greedy_cost(n, count)) {
    GreedySwapOptions g;
    g.evaluations = budget;
    g.seed = a.seed;
    g.threads = a.threads;
    EvaluationCache swap_cache([&shared](const Placement& x) { return shared(x); });
    out.push_back(greedy_swap_search(n, count, swap_cache, g));
  }
  return out;
}

// Every placement of `count` actuators rated through `shared` (so later
// searches of it compute nothing again): the certified optimum the study's
// searches are compared with.
SearchResult enumerate_placements(const std::string& what, int n, int count, EvaluationCache& shared, int threads,
                                  const Log& log) {
  log(what + ": exhaustive search over all " + std::to_string(binomial(n, count)) + " placements of " +
      std::to_string(count) + " actuators");
  EvaluationCache cache([&shared](const Placement& x) { return shared(x); });
  ExhaustiveOptions e;
  e.threads = threads;
  ProgressReporter bar("paper exhaustive " + what, "placements", log.quiet());
  return exhaustive_search(n, count, cache, e, [&bar](long d, long t, double b) { bar(d, t, b); });
}

// The certificate of `best` against the Gramian bound, with the surrogate's
// ranking over every set `enumerated` holds; none (said) when the model's
// damping allows no Gramian.
std::optional<CertificateRecord> enumerated_certificate(const PlacementProblem& problem, const Placement& best,
                                                        int count, EvaluationCache& enumerated, const Log& log) {
  try {
    return certificate_of(problem, placement::SurrogateKind::LogDet, best, count, &enumerated);
  } catch (const std::invalid_argument& e) {
    log(std::string("no certificate: ") + e.what());
    return std::nullopt;
  }
}

// The beams' AFSA-best 4-actuator placement (the paper searched only the
// tower; the "linear model vs the structure" part needs one per structure):
// AFSA with the paper's smallest setting (30 fish x 30 generations, Table 10)
// on the linear model, written as `optimize`
// writes it (afsa_4/), and its FMPC run.
// With `certify`, every placement is enumerated too (the certified optimum,
// and the Gramian surrogate's ranking over all of them), as for Figure 7.
void search_beam(Structure& s, const AfsaOptions& a, bool certify, const Log& log) {
  PlacementProblem problem(s.model(), PlacementObjectiveSpec{});
  EvaluationCache shared([&problem](const Placement& x) { return problem(x); });
  EvaluationCache cache([&shared](const Placement& x) { return shared(x); });
  const int count = 4, n = problem.candidate_count();
  SearchRecord out = search_description(problem, s.model_path, s.model().name, count);
  const SearchResult result = afsa_search(n, count, cache, a, Progress{});
  out.settings = afsa_search_settings(a, 0.0, s.model());
  out.settings.store_placements_before = 0;
  record_search(out, result);
  std::vector<SearchResult> others;
  if (certify) others.push_back(enumerate_placements(s.model().name, n, count, shared, a.threads, log));
  for (SearchResult& b : budget_baselines(n, count, shared, result, a)) others.push_back(std::move(b));
  record_comparison(out, result, others);
  if (certify) out.certificate = enumerated_certificate(problem, result.best, count, shared, log);
  const std::vector<std::string> best = problem.labels(result.best);
  record_runs(out, problem, result.best);
  write_optimize_file((s.dir / "afsa_4").string(), out);
  s.afsa_best = problem.actuators(result.best);
  write_case(s, s.afsa_best);
  log(s.model().name + ": AFSA 4 actuators, " + std::to_string(a.fish) + " fish x " + std::to_string(a.generations) +
      " generations: best " + case_folder(best) + ", objective " + std::to_string(result.best_objective));
}

struct CsvTableColumn {
  const reports::CsvTable* table;
  const char* column;
};

// The bulletin (best placement so far) of an AFSA run at `generation`, or at
// its last generation when it ran fewer; null without a history.
const Placement* bulletin_at(const SearchResult& r, long generation) {
  const Placement* at = nullptr;
  for (const HistoryPoint& p : r.history)
    if (p.step <= generation && !p.best.empty()) at = &p.best;
  return at;
}

// Tower (section 5.2): AFSA for 4 actuators with the exhaustive optimum
// (Figure 7, Table 8), the fish/generation cases of Table 10, 3 to 7
// actuators (Table 11), and FMPC runs of every best placement.
void run_tower(Structure& s, const StudyPlan& plan, const reports::PaperTables& paper, const Log& log,
               Timings& timings, nlohmann::json& seeds, nlohmann::json& tied) {
  write_case(s, {});
  const auto t_setup = Clock::now();
  PlacementProblem problem(s.model(), PlacementObjectiveSpec{});
  const double setup_s = std::chrono::duration<double>(Clock::now() - t_setup).count();
  const int n = problem.candidate_count();

  std::set<placement::Placement> found;  // every search's best placement (slots)
  // One store of computed objectives per actuator count: searches of one
  // count share what they computed; each counts its own evaluations.
  std::map<int, std::unique_ptr<EvaluationCache>> stores;
  auto store = [&](int count) -> EvaluationCache& {
    auto& p = stores[count];
    if (!p) p = std::make_unique<EvaluationCache>([&problem](const Placement& x) { return problem(x); });
    return *p;
  };
  auto search = [&](const std::string& folder, int count, const AfsaOptions& a, bool certify) -> SearchResult {
    EvaluationCache& shared = store(count);
    const long store_before = shared.evaluations();
    EvaluationCache cache([&shared](const Placement& x) { return shared(x); });
    std::string label = "AFSA " + std::to_string(count) + " actuators, " + std::to_string(a.fish) + " fish x " +
                        std::to_string(a.generations) + " generations";
    int last = -1;
    Progress progress = [&](long done, long total, double best) {
      int tenth = total > 0 ? static_cast<int>(10 * done / total) : 10;
      if (tenth != last && (tenth % 5 == 0)) log(label + ": " + std::to_string(done) + "/" + std::to_string(total) +
                                                 ", best " + std::to_string(best));
      last = tenth;
    };
    SearchRecord out = search_description(problem, s.model_path, s.model().name, count);
    const SearchResult result = afsa_search(n, count, cache, a, progress);
    out.settings = afsa_search_settings(a, setup_s, s.model());
    out.settings.store_placements_before = store_before;  // > 0: wall time covers new placements only
    std::vector<SearchResult> certificate;
    if (certify) {
      certificate.push_back(enumerate_placements(s.model().name, n, count, shared, a.threads, log));
      for (SearchResult& b : budget_baselines(n, count, shared, result, a)) certificate.push_back(std::move(b));
    }
    record_search(out, result);
    record_comparison(out, result, certificate);
    // The certified optimum's counterpart on the Gramian surrogate, and how
    // the surrogate orders every set the exhaustive search rated.
    if (certify) out.certificate = enumerated_certificate(problem, result.best, count, shared, log);
    const std::vector<std::string> best = problem.labels(result.best);
    record_runs(out, problem, result.best);
    write_optimize_file((s.dir / folder).string(), out);
    s.optimizations.push_back(folder);
    log(label + ": best " + case_folder(best) + ", objective " + std::to_string(result.best_objective));
    found.insert(result.best);
    return result;
  };

  SearchResult figure7;
  timings.run("optimize: Figure 7 (AFSA + exhaustive)",
              [&] { figure7 = search("afsa_4_figure7", 4, plan.figure7, plan.certify_figure7); });
  // Placements tied with the certified optimum (symmetry): every one within
  // kTieRelativeTolerance, from the store the exhaustive search filled.
  if (plan.certify_figure7) {
    nlohmann::json ties = nlohmann::json::array();
    const auto lowest = store(4).best(16);
    for (const auto& [slots, objective] : lowest)
      if (!lowest.empty() && reports::reaches(objective, lowest.front().second))
        ties.push_back({{"actuators", problem.labels(slots)}, {"objective", objective}});
    tied["tower"]["4"] = ties;
  }
  // Table 10: each of the paper's fish x generation cases with several seeds
  // (the spread and the success rate; evaluations are counted per search).
  timings.run("optimize: Table 10", [&] {
    for (auto [fish, gens] : plan.table10)
      for (int k = 0; k < plan.table10_seeds; ++k) {
        AfsaOptions a = plan.figure7;
        a.fish = fish;
        a.generations = gens;
        a.seed = plan.figure7.seed + static_cast<std::uint64_t>(k);
        search("table10_fish" + std::to_string(fish) + "_gen" + std::to_string(gens) + "_seed" +
                   std::to_string(a.seed),
               4, a, false);
      }
  });
  timings.run("optimize: Table 11", [&] {
    std::set<int> done;
    for (size_t r = 0; r < paper.table11.rows.size(); ++r) {
      int count = static_cast<int>(paper.table11.number(r, "actuator_count"));
      if (count == 0 || !done.insert(count).second) continue;
      search("table11_count" + std::to_string(count), count, plan.table11, false);
    }
  });
  seeds["afsa"] = plan.figure7.seed;

  // FMPC runs of every best placement; the plots (and Table 8) show the
  // lowest-objective 4-actuator one.
  timings.run("simulate: tower", [&] {
    double best_objective = INFINITY;
    for (const auto& slots : found) {
      const std::string folder = write_case(s, problem.actuators(slots));
      if (slots.size() != 4) continue;
      const double objective = read_simulation_result((s.dir / folder).string()).objective;
      if (objective < best_objective) {
        best_objective = objective;
        s.primary = folder;
        s.afsa_best = problem.actuators(slots);
      }
    }
    // The paper's own placements of Table 11 (3 to 7 actuators) and of
    // Figure 8 (its AFSA run's bulletin at generations 3 to 40), run exactly
    // as the paper gives them, beside ours.
    for (const CsvTableColumn& list : {CsvTableColumn{&paper.table11, "actuator_nodes"},
                                       CsvTableColumn{&paper.figure8, "actuator_nodes"}})
      for (size_t r = 0; r < list.table->rows.size(); ++r) {
        const std::vector<int> set = reports::parse_node_list(list.table->text(r, list.column));
        if (!set.empty()) write_case(s, nodal_actuators(s.model(), set));
      }
    // Figure 8's counterpart: our Figure 7 run's bulletin at the paper's
    // generations (the last generation run when the search was shorter).
    for (size_t r = 0; r < paper.figure8.rows.size(); ++r) {
      const long generation = static_cast<long>(paper.figure8.number(r, "generation"));
      const Placement* at = bulletin_at(figure7, generation);
      if (at) write_case(s, problem.actuators(*at));
    }
  });
  log(s.model().name + ": " + std::to_string(s.cases.size()) + " simulate runs written");
  s.key_cases = {"uncontrolled", s.primary};
  for (size_t r = 0; r < paper.table8.rows.size(); ++r)
    s.plot_nodes.push_back(static_cast<int>(paper.table8.number(r, "node")));
}

// The tower's placement under the scatter its model's uncertainty block
// describes (the paper gives none): a robust greedy-swap search rating every
// set of 4 by the CVaR 0.9 of eq. 40 over the training scenarios, then the
// nominal optimum, the robust optimum and the paper's set on fresh test
// scenarios, with the certificate of the robust set; through the study
// layer, exactly as `optimize --robust cvar:0.9 --method greedy-swap` runs it.
void run_robust(Structure& s, const StudyPlan& plan, const Log& log) {
  SearchSpec spec;
  spec.model = s.model_path;
  spec.analysis.end_time = plan.end_time_s;
  spec.count = 4;
  spec.method = SearchMethod::GreedySwap;
  spec.robust = "cvar:0.9";
  spec.scenarios = plan.robust_scenarios;
  spec.test_scenarios = plan.robust_test_scenarios;
  spec.threads = plan.figure7.threads;
  // Rated on their runs, as the study's other placement searches are (the
  // stability gate would cost three times the runs; with it the same sets
  // are chosen here: docs/performance.md).
  spec.require_stable = false;
  spec.store = "";
  StudyProgress progress;
  progress.note = [&log](const std::string& line) { log(line); };
  const SearchRecord r = optimize(spec, progress);
  write_optimize_file((s.dir / kRobustSearchDir).string(), r);
  s.optimizations.push_back(kRobustSearchDir);
  log(s.model().name + ": robust placement " + case_folder(r.result.best) + " over " +
      std::to_string(r.robust ? r.robust->training.scenarios.size() : 0) + " training scenarios");
}

// Sensitivity of the paper's FMPC case to the choices the paper leaves open
// (docs/reports.md, "What the controlled rate depends on"): the prediction
// horizon, the damping ratio, the input timing and a saturation limit, one at
// a time from the study's settings, each run written as `simulate` writes a
// case, under sensitivity/<parameter>/<value>/. The values the report shows
// are read from the runs' own records.
void run_sensitivity(const Structure& s, const std::vector<int>& paper_set, const Log& log) {
  const fs::path dir = s.dir / kSensitivityDir;
  const Model& base = s.model();
  int runs = 0;
  auto run = [&](const std::string& parameter, const std::string& value, const Model& model, const CaseOptions& options) {
    const ControlProblem problem(model, problem_options(model));
    const CaseRun r = run_case(problem, nodal_actuators(model, paper_set), options);
    CaseInfo info;
    info.model_path = s.model_path;
    info.label = "sensitivity: " + parameter + " " + value;
    info.prestress = s.prestress;
    const SimulationRecord rec = record_case(problem, r, info);
    write_simulation((dir / parameter / value).string(), rec);
    ++runs;
    return rec;
  };
  SimulationRecord unsaturated;
  for (int np : {5, 10, 20, 30, 50}) {
    Model m = base;
    m.control.prediction_horizon = np;
    m.control.control_horizon = std::min(base.control.control_horizon, np);
    SimulationRecord rec = run("prediction_horizon", std::to_string(np), m, case_options(m));
    if (np == base.control.prediction_horizon) unsaturated = std::move(rec);
  }
  if (base.damping.type == Damping::Type::Rayleigh && !base.damping.direct)
    for (const auto& [ratio, name] : {std::pair<double, const char*>{0.005, "0.005"}, {0.01, "0.01"}, {0.02, "0.02"},
                                     {0.05, "0.05"}}) {
      Model m = base;
      m.damping.ratio = ratio;
      run("damping_ratio", name, m, case_options(m));
    }
  for (InputTiming t : {InputTiming::Hold, InputTiming::NextSample}) {
    Model m = base;
    m.control.input_timing = t;
    run("input_timing", input_timing_name(t), m, case_options(m));
  }
  // A limit at a fraction of the unsaturated run's largest actuator force
  // (the models set none; the paper gives none for these runs).
  double peak = 0.0;
  for (const auto& a : unsaturated.result.actuators) peak = std::max(peak, a.peak);
  if (peak > 0.0 && std::isfinite(peak))
    for (const auto& [fraction, name] : {std::pair<double, const char*>{0.5, "0.5"}, {0.25, "0.25"}}) {
      CaseOptions o = case_options(base);
      o.saturation = SaturationMode::Clip;
      o.limit_N = fraction * peak;
      run("saturation", name, base, o);
    }
  log(s.model().name + ": " + std::to_string(runs) + " sensitivity runs of the paper's FMPC case");
}

// "Linear model vs the structure" (docs/reports.md): the paper's FMPC case
// and the AFSA-best case, with the uncontrolled baseline, on the linear model
// and on the nonlinear plant, both from the settled prestress. A settle or a
// run that fails is recorded with its reason, not hidden.
void run_plant_comparison(const Structure& s, const std::vector<int>& paper_set, const Log& log) {
  const fs::path dir = s.dir / kPlantComparisonDir;
  PlantComparisonFile file;
  file.prestress = PrestressMode::Settled;
  std::unique_ptr<PrestressState> state;
  std::unique_ptr<ControlProblem> problem;
  double setup_s = 0.0;
  try {
    const auto t = Clock::now();
    state = std::make_unique<PrestressState>(prestress_state(s.model(), PrestressMode::Settled));
    file.settle = prestress_record(*state);
    problem = std::make_unique<ControlProblem>(state->model, problem_options(state->model));
    setup_s = std::chrono::duration<double>(Clock::now() - t).count();
  } catch (const std::exception& e) {
    file.ok = false;
    file.reason = std::string("no linear model about the settled prestress: ") + e.what();
    write_plant_comparison(dir.string(), file);
    log(s.model().name + ": linear model vs the structure not run: " + file.reason);
    return;
  }
  const std::vector<std::pair<std::string, ActuatorSet>> cases{
      {"uncontrolled", {}}, {"paper", nodal_actuators(state->model, paper_set)}, {"afsa", s.afsa_best}};
  int failed = 0;
  for (PlantKind kind : {PlantKind::Linear, PlantKind::Nonlinear})
    for (const auto& [role, actuators] : cases) {
      if (role == "afsa" && actuators.empty()) continue;
      PlantRun run;
      run.plant = kind;
      run.role = role;
      run.folder = std::string(plant_kind_name(kind)) + "_" + role;
      run.actuators = actuator_labels(state->model, actuators);
      try {
        CasePlant plant;
        plant.kind = kind;
        plant.rest_lengths = state->rest_lengths;
        const CaseRun r = run_case(*problem, actuators, case_options(state->model), plant);
        CaseInfo info;
        info.model_path = s.model_path;
        info.label = std::string(plant_kind_name(kind)) + " plant, settled prestress, " +
                     (role == "uncontrolled" ? role : role + " " + default_case_label(run.actuators));
        info.setup_s = setup_s;
        info.prestress = file.settle;
        write_simulation((dir / run.folder).string(), record_case(*problem, r, info));
      } catch (const std::exception& e) {
        run.ok = false;
        run.reason = e.what();
        ++failed;
      }
      file.runs.push_back(run);
    }
  write_plant_comparison(dir.string(), file);
  log(s.model().name + ": linear model vs the structure, " + std::to_string(file.runs.size()) + " runs from the " +
      "settled prestress" + (failed ? ", " + std::to_string(failed) + " failed" : std::string()));
}

#ifdef TENSEGRITY_HAVE_RENDER
// The structure at rest (model.png) and its key cases side by side.
void render_structure(const Structure& s, const StudyPlan& plan, const Log& log) {
  std::ostringstream sink;
  render::RenderJob rest;
  rest.model_path = s.model_path;
  rest.out_dir = (s.dir / "picture").string();
  rest.animation.width = plan.width;
  rest.animation.height = plan.height;
  rest.progress = false;
  render::run_render_job(rest, sink);
  fs::rename(s.dir / "picture" / "frame_000000.png", s.dir / kPictureFile);
  fs::remove_all(s.dir / "picture");

  render::RenderJob job = rest;
  for (const auto& c : s.key_cases) job.result_dirs.push_back((s.dir / c).string());
  const fs::path anim = s.dir / "animation";
  job.out_dir = (anim / "frames").string();
  std::vector<reports::CaseResult> runs;
  std::vector<const reports::CaseResult*> shown;
  for (const auto& c : s.key_cases) runs.push_back(reports::read_case((s.dir / c).string(), true));
  for (const auto& r : runs) shown.push_back(&r);
  const reports::FrameRate rate = reports::structure_frame_rate(s.model(), shown);
  job.animation.schedule.fps = rate.fps;
  job.animation.schedule.speed = 1.0;
  const render::RenderSummary summary = render::run_render_job(job, sink);
  const std::vector<double> times = render::frame_times(job.animation.schedule, plan.end_time_s, s.problem->time_step());
  AnimationIndex a;
  a.title = "uncontrolled (left) and " + s.primary + " (right)";
  a.cases = s.key_cases;
  a.fps = rate.fps;
  a.motion_hz = rate.motion_hz;
  if (static_cast<int>(times.size()) == summary.frames) a.times_s = times;
  write_animation_index((anim / kAnimationFileName).string(), a);
  log(s.model().name + ": rendered " + std::to_string(summary.frames) + " frames at " + reports::fixed(rate.fps, 0) +
      " per simulated second (" + reports::fixed(rate.motion_hz, 3) + " Hz motion; " + summary.gl + ")");
}
#endif

// What a study folder holds (study.json names the structure folders).
const std::set<std::string>& study_entries() {
  static const std::set<std::string> entries{kStudyFileName, "report.html", "standard_beam", "clustered_beam", "tower"};
  return entries;
}

// The output folder is replaced as a whole by the new study: it must be new,
// empty or an earlier study (its marker lists what it wrote). A study written
// before the marker existed holds only the study's own entries.
void check_replaceable(const fs::path& out) {
  std::error_code ec;
  const bool legacy = fs::is_directory(out, ec) && !fs::exists(out / kOutputMarkerFile, ec) &&
                      fs::exists(out / kStudyFileName, ec) &&
                      std::all_of(fs::directory_iterator(out, ec), fs::directory_iterator(), [](const auto& e) {
                        return study_entries().count(e.path().filename().string()) > 0;
                      });
  if (!legacy) require_replaceable_folder(out.string(), "paper", "--out");
}

// The report names the folders as they are once the staging folder is in place.
void relocate_folders(reports::ReportInput& in, const std::string& from, const std::string& to) {
  const auto move = [&](std::string& dir) {
    if (dir.rfind(from, 0) == 0) dir = to + dir.substr(from.size());
  };
  for (auto& s : in.structures) {
    move(s.dir);
    for (auto& c : s.cases) move(c.dir);
    for (auto& r : s.optimizations) move(r.dir);
    if (s.plant_comparison) {
      move(s.plant_comparison->dir);
      for (auto& c : s.plant_comparison->cases)
        if (!c.dir.empty()) move(c.dir);
    }
  }
}

// The --json summary (docs/cli.md): paths under --out as the user gave it.
nlohmann::json paper_summary(const PaperOptions& given, const std::vector<Structure*>& structures, double seconds) {
  nlohmann::json j = summary_json("paper");
  j["out"] = given.out;
  j["quick"] = given.quick;
  j["models"] = given.models_dir;
  nlohmann::json list = nlohmann::json::array();
  for (const Structure* s : structures)
    list.push_back({{"key", s->key},
                    {"model", s->model_path},
                    {"folder", (fs::path(given.out) / s->key).string()},
                    {"cases", s->cases},
                    {"optimizations", s->optimizations}});
  j["structures"] = list;
  j["files"] = {{"report", (fs::path(given.out) / "report.html").string()},
                {"study", (fs::path(given.out) / kStudyFileName).string()}};
  j["seconds"] = seconds;
  return j;
}

int run_paper(const PaperOptions& given) {
  const Log log(given.output.quiet);
  std::error_code ec;
  if (!fs::is_directory(given.models_dir, ec))
    throw ModelError(given.models_dir, "--models",
                     "is not a folder of models; run from the repository (its models/ folder) or give --models DIR "
                     "(this build's bundled models: " + std::string(TENSEGRITY_SOURCE_DIR) + "/models)");
  // Assets first: a missing uPlot must stop the command before minutes of work.
  const reports::ReportAssets assets = reports::load_assets(TENSEGRITY_SOURCE_DIR);
  const StudyPlan plan = make_plan(given, assets.paper);
  limits::resolve_thread_count(given.threads, "--threads");
  check_replaceable(given.out);
  // Built in a staging folder that replaces --out whole at the end: a killed
  // run leaves the previous study (or none), never half of each.
  StagedFolder staged(given.out);
  PaperOptions o = given;
  o.out = staged.path();
  log(std::string(o.quick ? "quick study" : "the paper's study") + " into " + given.out + ", " +
      std::to_string(o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency())) + " threads");

  Timings timings;
  nlohmann::json seeds = nlohmann::json::object();
  std::vector<std::unique_ptr<Structure>> owned;
  timings.run("load models, build plants", [&] {
    owned.push_back(load_structure(o, plan, "standard_beam.json", "standard_beam", reports::kRoleStandardBeam, assets.paper));
    owned.push_back(
        load_structure(o, plan, "clustered_beam.json", "clustered_beam", reports::kRoleClusteredBeam, assets.paper));
    owned.push_back(load_structure(o, plan, "clustered_tower.json", "tower", reports::kRoleTower, assets.paper));
  });
  std::vector<Structure*> structures;
  for (auto& p : owned) {
    p->log = &log;
    structures.push_back(p.get());
  }
  timings.run("checks", [&] {
    for (const Structure* s : structures) write_check(*s);
  });
  log("checks written");
  timings.run("simulate: beams", [&] {
    run_beam(*structures[0], assets.paper, log);
    run_beam(*structures[1], assets.paper, log);
  });
  timings.run("optimize: beams (AFSA, 4 actuators)", [&] {
    search_beam(*structures[0], plan.beams, plan.certify_beams, log);
    search_beam(*structures[1], plan.beams, plan.certify_beams, log);
  });
  nlohmann::json tied = nlohmann::json::object();
  run_tower(*structures[2], plan, assets.paper, log, timings, seeds, tied);
  timings.run("optimize: tower under scatter (robust)", [&] { run_robust(*structures[2], plan, log); });
  timings.run("sensitivity of the paper's FMPC case", [&] {
    for (const Structure* s : structures) run_sensitivity(*s, reports::paper_actuators(s->role, assets.paper), log);
  });
  timings.run("linear model vs the structure", [&] {
    for (const Structure* s : structures) run_plant_comparison(*s, reports::paper_actuators(s->role, assets.paper), log);
  });
#ifdef TENSEGRITY_HAVE_RENDER
  if (o.render)
    timings.run("render", [&] {
      for (const Structure* s : structures) render_structure(*s, plan, log);
    });
#endif

  StudyFile study;
  study.title = std::string("The paper's study") + (o.quick ? " (quick)" : "");
  for (const Structure* s : structures) study.structures.push_back({s->key, s->role, s->primary, s->plot_nodes});
  nlohmann::json& meta = study.metadata;
  meta["version"] = TENSEGRITY_VERSION;
  // What a reader needs to repeat the study (the report's reproducibility block).
  meta["command"] = command_line().empty() ? std::string("tensegrity paper --out ") + given.out +
                                                 (o.quick ? " --quick" : "") +
                                                 (given.models_dir != "models" ? " --models " + given.models_dir : "")
                                           : command_line();
  meta["build"] = build_info_json();
  meta["date"] = utc_now_iso8601();
  for (const Structure* s : structures)
    meta["models"][s->key] = {{"file", s->model_path},
                              {"sha256", reports::sha256_hex(reports::read_text_file(s->model_path))}};
  nlohmann::json per = nlohmann::json::object();
  for (const Structure* s : structures) {
    const ProblemOptions& po = s->problem->options();
    per[s->key] = {{"model", s->model_path},
                   {"time_step_s", po.newmark.dt},
                   {"end_time_s", po.end_time},
                   {"Q", po.fmpc.Q},
                   {"R", po.fmpc.R},
                   {"prediction_horizon", po.fmpc.prediction_horizon},
                   {"control_horizon", po.fmpc.control_horizon},
                   {"input_timing", input_timing_name(po.fmpc.timing)}};
  }
  meta["parameters"] = {{"quick", o.quick},
                        {"end_time_s", plan.end_time_s},
                        {"structures", per},
                        {"figure7_afsa", afsa_settings_json(plan.figure7)},
                        {"table11_afsa", afsa_settings_json(plan.table11)},
                        {"beams_afsa", afsa_settings_json(plan.beams)},
                        {"table10_cases", plan.table10.size()},
                        {"table10_seeds", plan.table10_seeds},
                        {"threads", o.threads},
                        {"hardware_threads", std::thread::hardware_concurrency()}};
  meta["seeds"] = seeds;
  meta["tied_optima"] = tied;
  meta["timings_s"] = timings.json();
  write_study_file(o.out, study);

  const auto t_report = Clock::now();
  reports::ReportInput in = reports::collect_report({o.out}, {}, {o.models_dir});
  relocate_folders(in, o.out, given.out);
  in.metadata["timings_s"]["report"] = std::chrono::duration<double>(Clock::now() - t_report).count();
  const std::string report = (fs::path(o.out) / "report.html").string();
  reports::BuildOptions build;
  build.threads = o.threads;
  // Everything inline: report.html alone shows every frame (docs/reports.md).
  const reports::BuiltReport built = reports::write_report(in, assets, report, build);
  for (const auto& w : built.warnings) log("warning: " + w);
  write_output_marker(o.out, "paper");
  staged.commit();
  const std::string final_report = (fs::path(given.out) / "report.html").string();
  log("wrote " + final_report + " (" + reports::fixed(static_cast<double>(built.html.size()) / 1e6, 1) + " MB)");
  if (o.output.json) print_json(paper_summary(given, structures, log.seconds()));
  else if (o.output.text()) std::printf("report: %s (%.1f s)\n", final_report.c_str(), log.seconds());
  return kExitOk;
}

const RegisterCommand kRegister{
    "paper", "Run the paper's whole study (beams, tower, AFSA) and write one HTML report",
    [](CLI::App& sub) {
      auto o = std::make_shared<PaperOptions>();
      sub.add_option("--out,-o", o->out, "Output folder (report.html, study.json, one folder per structure)")
          ->capture_default_str();
      sub.add_flag("--quick", o->quick, "Shorter runs, smaller searches, fewer frames (under a minute)");
      sub.add_flag("!--no-render", o->render, "Skip the rendered frames");
      sub.add_flag("--certify-beams", o->certify_beams,
                   "Also enumerate every placement of the beams' 4 actuators (C(30, 4) = 27,405 closed-loop runs "
                   "per beam, about half a minute each on two cores) for a certified optimum, as Figure 7's is");
      sub.add_option("--threads", o->threads, "Worker threads of the searches (0: all cores)")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "AFSA seed, 0 to 2^64 - 1")->check(WholeNumber(0, UINT64_MAX))->capture_default_str();
      sub.add_option("--models", o->models_dir,
                     "Folder of the bundled models (standard_beam.json, clustered_beam.json, clustered_tower.json)")
          ->capture_default_str();
      o->output.add(sub);
      return [o] { return run_paper(*o); };
    },
    90};

}  // namespace
}  // namespace tensegrity::app
