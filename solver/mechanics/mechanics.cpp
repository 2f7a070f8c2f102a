#include "solver/mechanics/mechanics.hpp"
#include <vector>

#include "solver/mechanics/sparse_mechanics.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <stdexcept>

namespace tensegrity {

DofMap::DofMap(const Model& model) {
  dof.resize(model.nodes.size());
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int a = 0; a < 3; ++a) dof[n][a] = model.fixed[n][a] ? -1 : count++;
}

Eigen::SparseMatrix<double> DofMap::sparse_nodal_directions(const std::vector<int>& nodes,
                                                            const Eigen::Vector3d& direction) const {
  std::vector<Eigen::Triplet<double>> entries;
  for (size_t j = 0; j < nodes.size(); ++j)
    for (int a = 0; a < 3; ++a) {
      int d = dof.at(nodes[j])[a];
      if (d >= 0 && direction[a] != 0.0) entries.emplace_back(d, static_cast<int>(j), direction[a]);
    }
  Eigen::SparseMatrix<double> L(count, static_cast<Eigen::Index>(nodes.size()));
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

Eigen::MatrixXd DofMap::nodal_directions(const std::vector<int>& nodes,
                                         const Eigen::Vector3d& direction) const {
  return Eigen::MatrixXd(sparse_nodal_directions(nodes, direction));
}

Eigen::VectorXd given_prestress(const Model& model) {
  Eigen::VectorXd t(model.elements.size());
  for (size_t e = 0; e < model.elements.size(); ++e) t[e] = model.elements[e].prestress;
  return t;
}

double element_length(const Model& model, int e) {
  const auto& path = model.elements.at(e).path;
  double L = 0.0;
  for (size_t s = 1; s < path.size(); ++s)
    L += (model.nodes[path[s]].xyz - model.nodes[path[s - 1]].xyz).norm();
  return L;
}

double rest_length(const Model& model, int e, double t) {
  const Element& el = model.elements.at(e);
  const double EA = model.materials[el.material].E * el.area;
  const double strain = t / EA;  // Table 1 step 3: eps0 = q / (E A)
  if (strain <= -1.0)
    throw ModelError(model.file, el.label, "prestress " + std::to_string(t) +
                                               " N exceeds the member's axial capacity E A = " +
                                               std::to_string(EA) + " N (no positive rest length)");
  return element_length(model, e) / (1.0 + strain);
}

namespace {

// Gradient of the element's total length over all 3N node coordinates,
// accumulated segment by segment (Table 1, step 2: the elongation of a
// cluster is the sum of its segments' elongations).
template <typename Visit>
void for_each_segment(const Model& model, const Element& el, Visit&& visit) {
  for (size_t s = 1; s < el.path.size(); ++s) {
    int a = el.path[s - 1], b = el.path[s];
    Eigen::Vector3d d = model.nodes[b].xyz - model.nodes[a].xyz;
    double l = d.norm();
    visit(a, b, Eigen::Vector3d(d / l), l);
  }
}

// Axial stiffness EA / l0 of the whole element, l0 its rest length.
double axial_stiffness(const Model& model, int e, double t) {
  const Element& el = model.elements[e];
  return model.materials[el.material].E * el.area / rest_length(model, e, t);
}

}  // namespace

Eigen::VectorXd lumped_mass(const Model& model, const DofMap& dofs) {
  std::vector<double> node_mass = model.point_mass;
  for (const auto& el : model.elements) {
    double rhoA = model.materials[el.material].density * el.area;
    for_each_segment(model, el, [&](int a, int b, const Eigen::Vector3d&, double l) {
      node_mass[a] += 0.5 * rhoA * l;
      node_mass[b] += 0.5 * rhoA * l;
    });
  }
  Eigen::VectorXd m(dofs.count);
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int a = 0; a < 3; ++a)
      if (dofs.dof[n][a] >= 0) m[dofs.dof[n][a]] = node_mass[n];
  return m;
}

Eigen::MatrixXd equilibrium_matrix_full(const Model& model) {
  const Eigen::Index N = static_cast<Eigen::Index>(model.nodes.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * N, static_cast<Eigen::Index>(model.elements.size()));
  for (size_t e = 0; e < model.elements.size(); ++e)
    for_each_segment(model, model.elements[e], [&](int a, int b, const Eigen::Vector3d& u, double) {
      // A unit tension pulls node a towards b and b towards a.
      A.block<3, 1>(3 * a, static_cast<Eigen::Index>(e)) += u;
      A.block<3, 1>(3 * b, static_cast<Eigen::Index>(e)) -= u;
    });
  return A;
}

Eigen::MatrixXd equilibrium_matrix(const Model& model, const DofMap& dofs) {
  Eigen::MatrixXd full = equilibrium_matrix_full(model);
  Eigen::MatrixXd A(dofs.count, full.cols());
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int a = 0; a < 3; ++a)
      if (dofs.dof[n][a] >= 0) A.row(dofs.dof[n][a]) = full.row(3 * static_cast<Eigen::Index>(n) + a);
  return A;
}

Eigen::MatrixXd geometric_stiffness(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs.count, dofs.count);
  for (size_t e = 0; e < model.elements.size(); ++e)
    for_each_segment(model, model.elements[e], [&](int a, int b, const Eigen::Vector3d& u, double l) {
      // Table 1 step 5: (t / l)(I - e e^T) on [+ -; - +].
      Eigen::Matrix3d k = (t[static_cast<Eigen::Index>(e)] / l) * (Eigen::Matrix3d::Identity() - u * u.transpose());
      const int nodes[2] = {a, b};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          double sign = i == j ? 1.0 : -1.0;
          for (int p = 0; p < 3; ++p) {
            int r = dofs.dof[nodes[i]][p];
            if (r < 0) continue;
            for (int q = 0; q < 3; ++q) {
              int c = dofs.dof[nodes[j]][q];
              if (c >= 0) K(r, c) += sign * k(p, q);
            }
          }
        }
    });
  return K;
}

Eigen::MatrixXd stiffness(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t) {
  if (t.size() != static_cast<Eigen::Index>(model.elements.size()))
    throw std::logic_error("stiffness: prestress vector size does not match the element count");
  Eigen::MatrixXd K = geometric_stiffness(model, dofs, t);
  for (size_t e = 0; e < model.elements.size(); ++e) {
    // Table 1 steps 2-4: one axial stiffness EA / l0_total acting on the
    // summed elongation, g = d(total length)/dq; a single segment is the bar.
    const Eigen::VectorXd g = element_length_gradient(model, dofs, static_cast<int>(e));
    const double k = axial_stiffness(model, static_cast<int>(e), t[static_cast<Eigen::Index>(e)]);
    K.noalias() += k * g * g.transpose();
  }
  return K;
}

Eigen::VectorXd element_length_gradient(const Model& model, const DofMap& dofs, int e) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dofs.count);
  for_each_segment(model, model.elements.at(e), [&](int a, int b, const Eigen::Vector3d& u, double) {
    for (int p = 0; p < 3; ++p) {  // d l / d x_b = u, d l / d x_a = -u
      if (dofs.dof[a][p] >= 0) g[dofs.dof[a][p]] -= u[p];
      if (dofs.dof[b][p] >= 0) g[dofs.dof[b][p]] += u[p];
    }
  });
  return g;
}

Eigen::MatrixXd element_force_sensitivity(const Model& model, const DofMap& dofs,
                                          const Eigen::VectorXd& prestress) {
  const int ne = static_cast<int>(model.elements.size());
  if (prestress.size() != ne) throw std::logic_error("element_force_sensitivity: one prestress per element");
  Eigen::MatrixXd S(ne, dofs.count);
  for (int e = 0; e < ne; ++e)
    S.row(e) = axial_stiffness(model, e, prestress[e]) * element_length_gradient(model, dofs, e).transpose();
  return S;
}

Modes natural_modes(const Eigen::VectorXd& mass, const Eigen::MatrixXd& K) {
  Eigen::VectorXd s = mass.cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd Kt = s.asDiagonal() * K * s.asDiagonal();
  Kt = 0.5 * (Kt + Kt.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kt);
  if (eig.info() != Eigen::Success) throw std::runtime_error("eigenvalue solver did not converge");
  Modes m;
  m.omega2 = eig.eigenvalues();
  m.shapes = s.asDiagonal() * eig.eigenvectors();
  m.frequencies_hz = m.omega2.unaryExpr([](double w2) { return std::sqrt(std::max(w2, 0.0)) / (2.0 * M_PI); });
  return m;
}

std::pair<double, double> rayleigh_coefficients(const Model& model, const Eigen::VectorXd& mass,
                                                const Eigen::MatrixXd& K) {
  const Damping& d = model.damping;
  const bool need_modes = d.type != Damping::Type::None && !d.direct && d.by_modes;
  return rayleigh_from_modes(model, need_modes ? natural_modes(mass, K).omega2 : Eigen::VectorXd());
}

std::pair<double, double> rayleigh_from_modes(const Model& model, const Eigen::VectorXd& omega2) {
  const Damping& d = model.damping;
  if (d.type == Damping::Type::None) return {0.0, 0.0};
  if (d.direct) return {d.a0, d.a1};
  double w1, w2;
  if (d.by_modes) {
    if (omega2.size() < std::max(d.modes[0], d.modes[1]))
      throw std::logic_error("rayleigh_from_modes: the modes damping.modes names were not computed");
    double a = omega2[d.modes[0] - 1], b = omega2[d.modes[1] - 1];
    if (!(a > 0.0) || !(b > 0.0))
      throw ModelError(model.file, "damping.modes", "mode " + std::to_string(a > 0.0 ? d.modes[1] : d.modes[0]) +
                               " has no positive frequency (the structure is not stable)");
    w1 = std::sqrt(a);
    w2 = std::sqrt(b);
    if (std::abs(w1 - w2) <= 1e-9 * std::max(w1, w2))
      throw ModelError(model.file, "damping.modes",
                       "modes " + std::to_string(d.modes[0]) + " and " + std::to_string(d.modes[1]) +
                           " have the same frequency; Rayleigh damping would be set at one frequency only "
                           "(choose modes with distinct frequencies)");
  } else {
    w1 = 2.0 * M_PI * d.frequencies_hz[0];
    w2 = 2.0 * M_PI * d.frequencies_hz[1];
  }
  // zeta = a0 / (2 w) + a1 w / 2 at both frequencies.
  return {2.0 * d.ratio * w1 * w2 / (w1 + w2), 2.0 * d.ratio / (w1 + w2)};
}

Eigen::MatrixXd damping_matrix(const Model& model, const Eigen::VectorXd& mass, const Eigen::MatrixXd& K) {
  auto [a0, a1] = rayleigh_coefficients(model, mass, K);
  Eigen::MatrixXd C = a1 * K;
  C.diagonal() += a0 * mass;
  return C;
}

Mechanics::Mechanics(const Model& model) : Mechanics(model, given_prestress(model)) {}

Mechanics::Mechanics(const Model& model, const Eigen::VectorXd& t, Assembly how)
    : assembly(how), dofs(model), prestress(t) {
  mass = lumped_mass(model, dofs);
  if (how == Assembly::Sparse) {
    K_sparse = sparse_stiffness(model, dofs, prestress);
    std::tie(a0, a1) = sparse_rayleigh_coefficients(model, mass, K_sparse);
    return;
  }
  K = stiffness(model, dofs, prestress);
  std::tie(a0, a1) = rayleigh_coefficients(model, mass, K);  // damping_matrix's C, once
  C = a1 * K;
  C.diagonal() += a0 * mass;
}

}  // namespace tensegrity
