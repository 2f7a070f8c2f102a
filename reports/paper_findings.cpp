#include "reports/paper_findings.hpp"

#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace tensegrity::reports {

const char* finding_verdict_text(FindingVerdict v) {
  switch (v) {
    case FindingVerdict::Holds: return "holds";
    case FindingVerdict::HoldsInPart: return "holds only in part";
    case FindingVerdict::DoesNotHold: return "does not hold";
    case FindingVerdict::NotComputed: return "not computed";
  }
  return "";
}

namespace {

using Set = std::vector<int>;

Finding finding(int number, std::string claim, std::string criterion) {
  Finding f;
  f.number = number;
  f.claim = std::move(claim);
  f.criterion = std::move(criterion);
  return f;
}

// The pairs the paper's text names (section 5.1, the points under Table 5).
struct Pair {
  Set a, b;
};
const std::vector<Pair> kNearerPairs = {{{11, 12, 13}, {21, 22, 23}}, {{13, 14, 15, 18}, {23, 24, 25, 28}}};
const std::vector<Pair> kAlikePairs = {{{6, 11, 16}, {8, 13, 18}}, {{21, 22, 26, 27}, {23, 24, 25, 28}}};
constexpr int kObservedBeamNode = 33;  // Table 5 and Figure 5 observe node 33

std::string pct(double v) { return fixed(v, 2) + " %"; }
std::string set_text(const Set& s) { return "(" + format_node_list(s) + ")"; }

// Peak control rate of `node` under FMPC with `set` on structure s (NaN without both runs).
double rate_of(const StructureReport* s, const Set& set, int node) {
  if (!s) return kNaN;
  const int u = s->uncontrolled_case(), k = s->fmpc_case(set);
  if (u < 0 || k < 0) return kNaN;
  return control_rate_pct(s->cases[u].max_abs(node), s->cases[k].max_abs(node));
}

FindingVerdict verdict_of(int supporting, int compared, bool majority_is_enough) {
  if (compared == 0) return FindingVerdict::NotComputed;
  if (supporting == compared) return FindingVerdict::Holds;
  if (majority_is_enough && 2 * supporting > compared) return FindingVerdict::Holds;
  return supporting > 0 ? FindingVerdict::HoldsInPart : FindingVerdict::DoesNotHold;
}

struct Beams {
  const StructureReport* s[2];
  const char* name[2] = {"standard", "clustered"};
};

// Table 5's actuator sets in the paper's order (without "none").
std::vector<Set> table5_sets(const PaperTables& paper) {
  std::vector<Set> out;
  for (size_t r = 0; r < paper.table5.rows.size(); ++r) {
    Set s = parse_node_list(paper.table5.text(r, "actuator_nodes"));
    if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

// Table 11's placements by actuator count (count > 0) and its observed nodes.
std::map<int, Set> table11_sets(const PaperTables& paper, std::vector<int>& nodes) {
  std::map<int, Set> out;
  for (size_t r = 0; r < paper.table11.rows.size(); ++r) {
    const int count = static_cast<int>(paper.table11.number(r, "actuator_count"));
    const int node = static_cast<int>(paper.table11.number(r, "node"));
    if (std::find(nodes.begin(), nodes.end(), node) == nodes.end()) nodes.push_back(node);
    if (count > 0) out[count] = parse_node_list(paper.table11.text(r, "actuator_nodes"));
  }
  return out;
}

Finding clustered_beats_standard(const Beams& b, const PaperTables& paper) {
  Finding f = finding(1, "Clustered beats standard for the same actuators (\"for most cases\")",
            "clustered has the higher control rate in most comparisons (Table 5 at node 33, Table 4 per node)");
  int t5 = 0, n5 = 0, t4 = 0, n4 = 0;
  for (const Set& set : table5_sets(paper)) {
    const double rs = rate_of(b.s[0], set, kObservedBeamNode), rc = rate_of(b.s[1], set, kObservedBeamNode);
    if (!std::isfinite(rs) || !std::isfinite(rc)) continue;
    ++n5;
    if (rc > rs) ++t5;
  }
  for (size_t r = 0; r < paper.table4.rows.size(); ++r) {
    const int node = static_cast<int>(paper.table4.number(r, "node"));
    const double rs = rate_of(b.s[0], table4_actuators(), node), rc = rate_of(b.s[1], table4_actuators(), node);
    if (!std::isfinite(rs) || !std::isfinite(rc)) continue;
    ++n4;
    if (rc > rs) ++t4;
  }
  f.supporting = t5 + t4;
  f.compared = n5 + n4;
  f.verdict = verdict_of(f.supporting, f.compared, true);
  f.evidence = "clustered higher in " + std::to_string(t5) + " of " + std::to_string(n5) +
               " Table 5 policies (node 33) and in " + std::to_string(t4) + " of " + std::to_string(n4) +
               " Table 4 nodes";
  return f;
}

Finding more_actuators(const Beams& b, const StructureReport* tower, const PaperTables& paper) {
  Finding f = finding(2, "More actuators control better",
            "every Table 5 policy extended by one actuator has a higher rate at node 33, and every Table 11 "
            "placement a higher rate than the one with one actuator fewer, at each of its nodes");
  const std::vector<Set> sets = table5_sets(paper);
  auto sorted = [](Set s) {
    std::sort(s.begin(), s.end());
    return s;
  };
  for (const Set& small : sets)
    for (const Set& big : sets) {
      const Set sb = sorted(big), ss = sorted(small);
      if (big.size() != small.size() + 1 || !std::includes(sb.begin(), sb.end(), ss.begin(), ss.end())) continue;
      for (int k = 0; k < 2; ++k) {
        const double ra = rate_of(b.s[k], small, kObservedBeamNode), rb = rate_of(b.s[k], big, kObservedBeamNode);
        if (!std::isfinite(ra) || !std::isfinite(rb)) continue;
        ++f.compared;
        if (rb > ra) ++f.supporting;
        append_item(f.evidence, "; ", std::string(b.name[k]) + " " + set_text(small) + " " + pct(ra) + " -> " +
                                          set_text(big) + " " + pct(rb));
      }
    }
  std::vector<int> nodes;
  const auto t11 = table11_sets(paper, nodes);
  for (int node : nodes) {
    double prev = kNaN;
    std::string seq;
    for (const auto& [count, set] : t11) {
      const double r = rate_of(tower, set, node);
      if (std::isfinite(prev) && std::isfinite(r)) {
        ++f.compared;
        if (r > prev) ++f.supporting;
      }
      append_item(seq, " -> ", pct(r));
      prev = r;
    }
    if (tower) append_item(f.evidence, "; ", "tower node " + std::to_string(node) + ", 3 to 7 actuators: " + seq);
  }
  f.verdict = verdict_of(f.supporting, f.compared, false);
  return f;
}

Finding pairs_finding(int number, const std::string& claim, const std::string& criterion, const Beams& b,
                      const std::vector<Pair>& pairs, bool alike) {
  Finding f = finding(number, claim, criterion);
  for (const Pair& p : pairs)
    for (int k = 0; k < 2; ++k) {
      const double ra = rate_of(b.s[k], p.a, kObservedBeamNode), rb = rate_of(b.s[k], p.b, kObservedBeamNode);
      if (!std::isfinite(ra) || !std::isfinite(rb)) continue;
      ++f.compared;
      const bool agrees = alike ? std::abs(ra - rb) < kAlikePoints : rb > ra;
      if (agrees) ++f.supporting;
      append_item(f.evidence, "; ", std::string(b.name[k]) + " " + set_text(p.a) + " " + pct(ra) +
                                        (alike ? " vs " : " vs nearer ") + set_text(p.b) + " " + pct(rb));
    }
  f.verdict = verdict_of(f.supporting, f.compared, false);
  return f;
}

Finding diminishing_gains(const StructureReport* tower, const PaperTables& paper) {
  Finding f = finding(4, "The gain per added actuator diminishes (tower, 3 to 7 actuators)",
            "each added actuator of Table 11 gains fewer points than the one before, at each node");
  std::vector<int> nodes;
  const auto t11 = table11_sets(paper, nodes);
  for (int node : nodes) {
    std::vector<double> rates;
    for (const auto& kv : t11) rates.push_back(rate_of(tower, kv.second, node));
    std::string seq;
    double prev_gain = kNaN;
    for (size_t i = 1; i < rates.size(); ++i) {
      const double gain = rates[i] - rates[i - 1];
      if (std::isfinite(prev_gain) && std::isfinite(gain)) {
        ++f.compared;
        if (gain < prev_gain) ++f.supporting;
      }
      append_item(seq, ", ", fixed(gain, 2));
      prev_gain = gain;
    }
    if (tower) append_item(f.evidence, "; ", "node " + std::to_string(node) + " gains " + seq + " points");
  }
  f.verdict = verdict_of(f.supporting, f.compared, false);
  return f;
}

Finding similar_layers(const StructureReport* tower, const PaperTables& paper) {
  Finding f = finding(6, "One policy gives similar rates at every tower layer (Table 11, nodes 15, 13, 18)",
            "the spread of a placement's rates over the layers is under " + fixed(kSimilarSpreadPoints, 0) + " points");
  std::vector<int> nodes;
  const auto t11 = table11_sets(paper, nodes);
  double paper_spread = 0.0;
  for (const auto& [count, set] : t11) {
    std::vector<double> ours, theirs;
    for (size_t r = 0; r < paper.table11.rows.size(); ++r)
      if (static_cast<int>(paper.table11.number(r, "actuator_count")) == count)
        theirs.push_back(paper.table11.number(r, "control_rate_pct"));
    for (int node : nodes) ours.push_back(rate_of(tower, set, node));
    if (!theirs.empty())
      paper_spread = std::max(paper_spread, *std::max_element(theirs.begin(), theirs.end()) -
                                                *std::min_element(theirs.begin(), theirs.end()));
    if (std::any_of(ours.begin(), ours.end(), [](double v) { return !std::isfinite(v); })) continue;
    const double spread = *std::max_element(ours.begin(), ours.end()) - *std::min_element(ours.begin(), ours.end());
    ++f.compared;
    if (spread < kSimilarSpreadPoints) ++f.supporting;
    std::string rates;
    for (double r : ours) append_item(rates, " / ", fixed(r, 2));
    append_item(f.evidence, "; ", set_text(set) + " " + rates + " % (spread " + fixed(spread, 2) + ")");
  }
  f.criterion += " (the paper's largest spread is " + fixed(paper_spread, 2) + " points)";
  f.verdict = verdict_of(f.supporting, f.compared, false);
  return f;
}

// Peak control rate of `node` on the nonlinear structure under the
// comparison's "paper" case, when that case has `set` (NaN otherwise).
double structure_rate_of(const StructureReport* s, const Set& set, int node) {
  if (!s || !s->plant_comparison || !s->plant_comparison->file.ok) return kNaN;
  const PlantComparison& pc = *s->plant_comparison;
  const CaseResult *u = pc.find(PlantKind::Nonlinear, "uncontrolled"), *c = pc.find(PlantKind::Nonlinear, "paper");
  if (!u || !c) return kNaN;
  Set a = label_nodes(c->actuators()), b = set;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b ? control_rate_pct(u->max_abs(node), c->max_abs(node)) : kNaN;
}

Finding clustered_beats_standard_on_structure(const Beams& b, const PaperTables& paper) {
  Finding f = finding(1, "Clustered beats standard for the same actuators (\"for most cases\")",
                      "clustered has the higher control rate at most Table 4 nodes, actuators " +
                          format_node_list(table4_actuators()) + ", on the structure");
  for (size_t r = 0; r < paper.table4.rows.size(); ++r) {
    const int node = static_cast<int>(paper.table4.number(r, "node"));
    const double rs = structure_rate_of(b.s[0], table4_actuators(), node),
                 rc = structure_rate_of(b.s[1], table4_actuators(), node);
    if (!std::isfinite(rs) || !std::isfinite(rc)) continue;
    ++f.compared;
    if (rc > rs) ++f.supporting;
    append_item(f.evidence, "; ", "node " + std::to_string(node) + " standard " + pct(rs) + ", clustered " + pct(rc));
  }
  f.verdict = verdict_of(f.supporting, f.compared, true);
  return f;
}

}  // namespace

std::vector<Finding> paper_findings_on_structure(const ReportInput& in, const PaperTables& paper) {
  const Beams b{{in.by_role(kRoleStandardBeam), in.by_role(kRoleClusteredBeam)}};
  std::vector<Finding> out = paper_findings(in, paper);
  for (Finding& f : out) {
    f.verdict = FindingVerdict::NotComputed;
    f.supporting = f.compared = 0;
    f.evidence = "the structure was run only with the paper's and the AFSA-best placements, which this finding "
                 "does not compare";
  }
  Finding f1 = clustered_beats_standard_on_structure(b, paper);
  if (f1.compared > 0) out[0] = f1;
  else out[0].evidence = "no runs of both beams on the structure";
  return out;
}

std::vector<Finding> paper_findings(const ReportInput& in, const PaperTables& paper) {
  const Beams b{{in.by_role(kRoleStandardBeam), in.by_role(kRoleClusteredBeam)}};
  const StructureReport* tower = in.by_role(kRoleTower);
  std::vector<Finding> out;
  out.push_back(clustered_beats_standard(b, paper));
  out.push_back(more_actuators(b, tower, paper));
  out.push_back(pairs_finding(3, "Actuators nearer the observed node control better",
                              "the nearer set of each pair the text names has the higher rate at node 33", b,
                              kNearerPairs, false));
  out.push_back(diminishing_gains(tower, paper));
  out.push_back(pairs_finding(5, "Upper or lower nodes at the same distance control alike",
                              "the two sets of each pair the text names are within " + fixed(kAlikePoints, 0) +
                                  " point at node 33",
                              b, kAlikePairs, true));
  out.push_back(similar_layers(tower, paper));
  for (Finding& f : out)
    if (f.evidence.empty()) f.evidence = "no runs of the sets this finding compares";
  return out;
}

}  // namespace tensegrity::reports
