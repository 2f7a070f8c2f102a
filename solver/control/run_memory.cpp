#include "solver/control/run_memory.hpp"

#include "solver/model/limits.hpp"
#include "solver/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tensegrity {
namespace {

constexpr double kDouble = sizeof(double);
constexpr double kCsvBytesPerValue = 24.0;  // shortest round-trip form and a comma

}  // namespace

double closed_loop_plant_bytes(const ClosedLoopSize& s) {
  const double n = s.dofs, N1 = s.steps + 1, NpXi = s.prediction_horizon * s.outputs;
  const double r = s.modes > 0 ? std::min(s.modes, n) : n;
  double doubles = 3 * n * N1                 // load history, built once and copied into the core
                   + 2 * r * s.steps          // modal load forcing D
                   + (r + s.report_rows) * N1  // the stored uncontrolled run and its outputs
                   + NpXi * 2 * r             // F over the horizon (eq. 34)
                   + 24 * s.candidates           // their patterns and force changes, sparse (a node's or a member's few entries a column)
                   + 6 * (s.outputs + s.report_rows)        // Sbar and the report rows, sparse selections
                   + 2 * r * s.outputs + s.report_rows * r;  // the same in the basis (Sz, report_basis)
  if (s.modes > 0)
    doubles += 6 * n * r                  // shapes, their inverse, the static residual's
               + (n + s.report_rows) * N1  // the load's static residual and its outputs
               + 60 * n;                  // sparse K, its factors, the element-force sensitivity (banded)
  else
    doubles += 2 * NpXi * s.candidates  // unit responses at t0 and t1 (eqs. 32-33)
               + 4 * n * s.candidates   // the dense patterns they come from and their maps to the basis
               + 24 * n * n;            // M, C, K, modes, transitions (2n x 2n)
  return kDouble * doubles;
}

double closed_loop_run_bytes(const ClosedLoopSize& s) {
  const double n = s.dofs, N1 = s.steps + 1, m = s.actuators, NcM = s.control_horizon * m;
  const double NpXi = s.prediction_horizon * s.outputs;
  // G (eq. 25) and the transposed copy the rank update of G^T Q G makes;
  // G^T Q G + R, its symmetric copy and its Cholesky factor.
  const double r = s.modes > 0 ? std::min(s.modes, n) : n;
  double doubles = 2 * NpXi * NcM
                   + 3 * NcM * NcM
                   + NcM * m + NpXi * m + 2 * n * m
                   + (r + m + s.report_rows) * N1;  // states, forces and outputs of every step
  if (s.modes > 0) doubles += 2 * NpXi * m + 2 * r * m;  // the actuators' unit responses, formed per run
  if (s.full_gains) doubles += 2 * NcM * 2 * r;
  return kDouble * doubles;
}

double closed_loop_bytes(const ClosedLoopSize& s) {
  double bytes = closed_loop_plant_bytes(s) + std::max(1.0, s.threads) * closed_loop_run_bytes(s);
  if (s.history_columns > 0) {
    const double N1 = s.steps + 1;
    bytes += kDouble * (s.dofs + s.actuators) * N1                       // recorded q and u
             + (kDouble + kCsvBytesPerValue) * N1 * s.history_columns;  // the table and its CSV text
  }
  return bytes;
}

ClosedLoopSize closed_loop_size(const Model& model, const ProblemOptions& options, int actuators, int threads,
                                bool history) {
  ClosedLoopSize s;
  double free_nodes = 0;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    for (int a = 0; a < 3; ++a) s.dofs += model.fixed[i][a] ? 0 : 1;
    free_nodes += model.is_free_node(static_cast<int>(i)) ? 1 : 0;
  }
  s.report_rows = free_nodes;
  s.candidates = static_cast<double>(model.control.candidates.size());
  s.outputs = model.control.observed_nodes.empty() ? free_nodes : static_cast<double>(model.control.observed_nodes.size());
  s.prediction_horizon = options.fmpc.prediction_horizon;
  s.control_horizon = options.fmpc.control_horizon;
  s.steps = std::max(1.0, std::round(options.end_time / options.newmark.dt));
  s.actuators = actuators;
  s.threads = threads;
  s.full_gains = true;
  if (truncates(options.modes, static_cast<int>(s.dofs)))
    s.modes = options.modes.kind == ModeSelection::Kind::Count ? options.modes.count : kModeEstimate;
  if (history) s.history_columns = 1 + 4 * free_nodes + actuators + static_cast<double>(model.elements.size());
  return s;
}

void require_closed_loop_memory(const Model& model, const ProblemOptions& options, int actuators, int threads,
                                bool history) {
  const ClosedLoopSize s = closed_loop_size(model, options, actuators, threads, history);
  // Which of the two untrusted sizes makes the study large.
  ClosedLoopSize short_horizon = s, short_run = s;
  short_horizon.prediction_horizon = short_horizon.control_horizon = 1;
  short_run.steps = 1;
  const bool horizon = closed_loop_bytes(short_run) > closed_loop_bytes(short_horizon);
  const ProblemOptions own = problem_options(model);
  std::string place;
  if (horizon)
    place = options.fmpc.prediction_horizon == own.fmpc.prediction_horizon && options.fmpc.control_horizon == own.fmpc.control_horizon
                ? "control.prediction_horizon"
                : "--prediction-horizon";
  else
    place = options.end_time == own.end_time && options.newmark.dt == own.newmark.dt ? "analysis.end_time"
                                                                                  : "--end-time / --time-step";
  std::ostringstream what;
  what << "the closed loop (" << s.dofs << " DOFs, " << s.outputs << " outputs, " << actuators
       << " actuator(s), horizons Np = " << s.prediction_horizon << " and Nc = " << s.control_horizon << ", "
       << s.steps << " steps";
  if (threads > 1) what << ", " << threads << " runs at once";
  if (history) what << ", recorded history";
  what << ")";
  limits::require_memory(closed_loop_bytes(s), what.str(), model.file, place);
}

}  // namespace tensegrity
