// Counterparts of the paper's Figures 8 and 9 (section 5.2, the clustered
// tower), from the study's runs on our model:
// - Figure 8: the displacement of node 25 in X under the AFSA bulletin's
//   placement at generations 3, 10, 20, 30 and 40, for our Figure 7 search
//   and for the placements the paper reports at those generations;
// - Figure 9: nodal displacement in X against each actuator's force under the
//   optimal placement, for the nodes of Table 11 (15, 13, 18).
#pragma once

#include "reports/charts.hpp"
#include "reports/paper_tables.hpp"
#include "reports/report_input.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

// One curve of Figure 8: a placement and the generations at which it was the
// bulletin (several when it held across them), with its FMPC run.
struct StageCurve {
  std::vector<long> generations;
  std::vector<std::string> actuators;  // labels
  int case_index = -1;                 // into the structure's cases; -1: not run
};

struct Figure8Stages {
  int node = 0;                        // the node the paper plots
  const OptimizeResult* search = nullptr;  // our Figure 7 search (null: none)
  std::vector<StageCurve> ours, paper;
};

// The search the study ran for Figure 7: the folder afsa_4_figure7, else the
// 4-actuator AFSA run with the longest history.
const OptimizeResult* figure7_search(const StructureReport& tower);

// Best placement of an AFSA history at `generation` (its last one when the
// search ran fewer generations); empty without a history.
std::vector<std::string> bulletin_at(const OptimizeResult& search, long generation);

Figure8Stages figure8_stages(const StructureReport& tower, const PaperTables& paper);

// "Node 25 (X)" style charts: one curve per stage, the uncontrolled run dashed.
ChartSpec figure8_chart(const std::string& id, const StructureReport& tower, const std::vector<StageCurve>& curves,
                        int node, const std::string& title);

// Table 11's nodes in the order the paper lists them (Figure 9's panels).
std::vector<int> figure9_nodes(const PaperTables& paper);

// A node's displacement (x, sorted ascending) against every nodal-force
// actuator's force at the same instants, as points; the saturation limit as
// dashed lines when set. Empty series without a history.
ChartSpec displacement_force_chart(const std::string& id, const CaseResult& c, int node);

// What Figure 8 shows, from the runs: each stage's peak |u| at the node
// against the last stage's (the paper: the earlier stages are "quite close"
// to the optimum).
std::string figure8_note(const StructureReport& tower, const std::vector<StageCurve>& curves, int node,
                         const std::string& whose);

// Figure 9's caption: the actuators' peak forces, their spread and the
// saturation limit (the paper: forces "relatively uniform" and within it).
std::string figure9_caption(const CaseResult& c, int node);

// "X", "Y", "Z" for a unit axis, else "the observed direction".
std::string direction_name(const Eigen::Vector3d& d);

}  // namespace tensegrity::reports
