// A case's runs turned into the record its files hold (result.json +
// history.csv, solver/records/run_record.hpp): the one conversion `simulate`
// and the paper study both use, so that the same case gives the same files
// whoever ran it.
#pragma once

#include "solver/control/case_run.hpp"
#include "solver/mechanics/prestress_state.hpp"
#include "solver/records/run_record.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tensegrity {

struct CaseInfo {
  std::string model_path;  // as the user gave it
  std::string label;       // empty: default_case_label
  double setup_s = 0.0;    // time to build the control problem
  std::optional<PrestressRecord> prestress;  // the prestress state the run starts from
};

// The `prestress` block of a run from `state`: the mode, how far it is from
// the model's own forces and, for a settled state, how far the nodes moved
// and the settled coordinates the displacements are about.
PrestressRecord prestress_record(const PrestressState& state);

// "uncontrolled", or "fmpc n28,n31,n32,n33".
std::string default_case_label(const std::vector<std::string>& actuator_labels);

SimulationRecord record_case(const ControlProblem& problem, const CaseRun& run, const CaseInfo& info);

}  // namespace tensegrity
