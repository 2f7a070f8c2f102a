// The lowest natural frequencies of the linear model about a prestress state
// (the model's own forces, or the settled state the nonlinear plant starts
// from; solver/mechanics/prestress_state.hpp), with the Rayleigh damping
// ratio there: where the load's frequency sits against the modes decides how
// strongly the lightly damped linear response is amplified.
#pragma once

#include "solver/model/model.hpp"
#include "solver/model/prestress_mode.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

struct StateModes {
  PrestressMode mode = PrestressMode::AsGiven;
  std::vector<double> frequencies_hz;  // lowest first
  double a0 = 0.0, a1 = 0.0;           // Rayleigh coefficients of that state's linear model (1/s, s)
  std::string error;                   // why they could not be computed (empty: they were)

  double first_hz() const;             // NaN without one
  // zeta(f) = a0 / (2 w) + a1 w / 2 at f (Hz).
  double damping_ratio(double f_hz) const;
};

// Forms the state (a settle for PrestressMode::Settled) and its lowest
// `count` frequencies; a state that cannot be formed comes back with `error`.
StateModes state_modes(const Model& model, PrestressMode mode, int count);

}  // namespace tensegrity::reports
