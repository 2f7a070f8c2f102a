#include "reports/prestress_modes.hpp"

#include "reports/paper_verdict.hpp"
#include "reports/result_reader.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "solver/mechanics/prestress_state.hpp"

#include <algorithm>
#include <stdexcept>

namespace tensegrity::reports {

double StateModes::first_hz() const { return frequencies_hz.empty() ? kNaN : frequencies_hz.front(); }

double StateModes::damping_ratio(double f_hz) const { return rayleigh_ratio(a0, a1, f_hz); }

StateModes state_modes(const Model& model, PrestressMode mode, int count) {
  StateModes out;
  out.mode = mode;
  try {
    const PrestressState state = prestress_state(model, mode);
    const Mechanics m(state.model);
    const Modes modes = natural_modes(m.mass, m.K);
    for (int i = 0; i < std::min<int>(count, static_cast<int>(modes.frequencies_hz.size())); ++i)
      out.frequencies_hz.push_back(modes.frequencies_hz[i]);
    out.a0 = m.a0;
    out.a1 = m.a1;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace tensegrity::reports
