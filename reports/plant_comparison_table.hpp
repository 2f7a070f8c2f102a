// The "does the controller work on the structure?" table of one structure:
// its uncontrolled, paper and AFSA-best cases on the nonlinear plant (first)
// and on the linear model, both from the settled prestress, linear rows
// outside the model's range marked and not rated, with peak, steady-state and
// RMS control rates of the headline node, eq. 40 objectives (the run's, the
// uncontrolled run's on the same plant, and for a nonlinear run the same
// controller's on the linear model), Newton iterations and validity verdicts.
#pragma once

#include "reports/html_table.hpp"
#include "reports/paper_tables.hpp"
#include "reports/prestress_modes.hpp"
#include "reports/report_input.hpp"

#include <string>

namespace tensegrity::reports {

// A linear run whose peak displacement fails the small-displacement check
// (validity): outside the linear model's range, so its rates rate nothing.
bool outside_linear_range(const PlantRun& run, const CaseResult& c);

HtmlTable plant_comparison_table(const StructureReport& s, const PaperTables& paper, const std::string& id);
// The validity checks (validity.hpp) of the same runs, one row per run.
HtmlTable plant_validity_table(const StructureReport& s, const std::string& id);
// The lowest frequencies about each prestress state beside the load's, the
// damping ratio at the first mode and at the load, and the mode nearest the
// load; one sentence per state saying whether the load sits in that mode's
// half-power band (|1 - f_load / f| <= 2 zeta: resonant).
HtmlTable state_modes_table(const std::vector<StateModes>& states, double load_hz, const std::string& id);
std::string state_modes_sentence(const std::vector<StateModes>& states, double load_hz);
// Which state the structure's runs start from and why their numbers differ
// from the tables' (the model's prestress as given, and its equilibrium).
std::string start_state_text(const StructureReport& s);

// One line on the settled state the runs start from (or why there is none).
std::string settle_summary(const PlantComparison& c);

}  // namespace tensegrity::reports
