#include "solver/dynamics/load_response.hpp"

#include "solver/mechanics/mechanics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace tensegrity {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The loads' common circular frequency, or NaN (with the reason).
double common_omega(const Model& model, std::string& note) {
  double omega = kNaN;
  for (const Load& l : model.loads) {
    if (l.function.type != TimeFunction::Type::Sine) {
      note = "a load is not a sinusoid";
      return kNaN;
    }
    if (std::isnan(omega)) omega = l.function.omega;
    else if (l.function.omega != omega) {
      note = "the loads have different frequencies";
      return kNaN;
    }
  }
  if (!(omega > 0.0)) note = "the load frequency is zero";
  return omega > 0.0 ? omega : kNaN;
}

}  // namespace

LoadResponse load_response(const Model& model) {
  const Mechanics m(model);
  const DofMap& dofs = m.dofs;
  const int n = dofs.count;
  if (n < 1) throw ModelError(model.file, "supports", "the structure has no free degree of freedom");
  if (model.loads.empty()) throw ModelError(model.file, "loads", "the model has no load to answer");
  LoadResponse r;
  const Modes modes = natural_modes(m.mass, m.K);
  // Relative to the stiffest mode: round-off leaves a mechanism's zero
  // eigenvalue at about 1e-16 of it.
  if (!(modes.omega2[0] > 1e-12 * modes.omega2.maxCoeff()))
    throw ModelError(model.file, "members", "the stiffness is singular or indefinite (a mechanism): no static response");
  r.first_mode_hz = modes.frequencies_hz[0];

  Eigen::VectorXd amplitude = Eigen::VectorXd::Zero(n);
  Eigen::VectorXcd phasor = Eigen::VectorXcd::Zero(n);
  for (const Load& l : model.loads) {
    if (l.nodes.empty()) continue;
    const Eigen::VectorXd pattern = dofs.nodal_directions(l.nodes, l.direction).rowwise().sum();
    amplitude += l.function.amplitude * pattern;
    // a sin(w t + phi) = Im(a e^{i phi} e^{i w t})
    phasor += l.function.amplitude * std::polar(1.0, l.function.phase) * pattern.cast<std::complex<double>>();
  }
  r.static_q = Eigen::LDLT<Eigen::MatrixXd>(m.K).solve(amplitude);

  const double omega = common_omega(model, r.harmonic_note);
  r.load_hz = omega / (2.0 * M_PI);
  if (std::isnan(omega)) return r;
  Eigen::MatrixXcd D = m.K.cast<std::complex<double>>();
  D.diagonal() -= (omega * omega * m.mass).cast<std::complex<double>>();
  if (m.C.size()) D += std::complex<double>(0.0, omega) * m.C.cast<std::complex<double>>();
  r.harmonic_q = Eigen::PartialPivLU<Eigen::MatrixXcd>(D).solve(phasor);
  if (!r.harmonic_q.allFinite()) {
    r.harmonic_q.resize(0);
    r.harmonic_note = "the load frequency meets an undamped natural frequency";
  }
  return r;
}

namespace {
template <class V>
auto along(const Model& model, const V& q, int node, const Eigen::Vector3d& d) {
  const DofMap dofs(model);
  typename V::Scalar s(0.0);
  for (int axis = 0; axis < 3; ++axis)
    if (dofs(node, axis) >= 0) s += d[axis] * q[dofs(node, axis)];
  return s;
}
}  // namespace

double static_displacement(const Model& model, const LoadResponse& r, int node, const Eigen::Vector3d& direction) {
  return along(model, r.static_q, node, direction);
}

double harmonic_amplitude(const Model& model, const LoadResponse& r, int node, const Eigen::Vector3d& direction) {
  if (r.harmonic_q.size() == 0) return kNaN;
  return std::abs(along(model, r.harmonic_q, node, direction));
}

}  // namespace tensegrity
