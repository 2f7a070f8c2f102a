#include "solver/mechanics/sparse_mechanics.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace tensegrity {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Adds sign * k (3x3) between the free DOFs of nodes a (rows) and b (columns).
void add_block(Triplets& out, const DofMap& dofs, int a, int b, const Eigen::Matrix3d& k) {
  for (int p = 0; p < 3; ++p) {
    const int r = dofs.dof[a][p];
    if (r < 0) continue;
    for (int q = 0; q < 3; ++q) {
      const int c = dofs.dof[b][q];
      if (c >= 0 && k(p, q) != 0.0) out.emplace_back(r, c, k(p, q));
    }
  }
}

// d(total length)/d(node coordinates) of element e, node by node (Table 1, step 2).
std::map<int, Eigen::Vector3d> node_gradients(const Model& model, int e) {
  std::map<int, Eigen::Vector3d> g;
  const auto& path = model.elements[e].path;
  for (size_t s = 1; s < path.size(); ++s) {
    const int a = path[s - 1], b = path[s];
    const Eigen::Vector3d u = (model.nodes[b].xyz - model.nodes[a].xyz).normalized();
    g.try_emplace(a, Eigen::Vector3d::Zero()).first->second -= u;
    g.try_emplace(b, Eigen::Vector3d::Zero()).first->second += u;
  }
  return g;
}

double axial(const Model& model, int e, double t) {
  const Element& el = model.elements[e];
  return model.materials[el.material].E * el.area / rest_length(model, e, t);
}

SparseMatrix from_triplets(int rows, int cols, const Triplets& t) {
  SparseMatrix A(rows, cols);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// M^-1/2 K M^-1/2, symmetrized.
SparseMatrix mass_normalized(const Eigen::VectorXd& mass, const SparseMatrix& K) {
  const Eigen::VectorXd s = mass.cwiseSqrt().cwiseInverse();
  SparseMatrix Kt = s.asDiagonal() * K * s.asDiagonal();
  SparseMatrix KtT = Kt.transpose();
  return 0.5 * (Kt + KtT);
}


}  // namespace

SparseMatrix shifted(const SparseMatrix& A, double sigma) {
  SparseMatrix I(A.rows(), A.cols());
  I.setIdentity();
  return A - sigma * I;
}

void SparseShiftInvert::set_shift(double sigma) {
  ldlt_.compute(shifted(A_, sigma));
  if (ldlt_.info() != Eigen::Success) throw std::runtime_error("shift-invert factorization failed");
}

void SparseShiftInvert::perform_op(const double* x, double* y) const {
  Eigen::Map<Eigen::VectorXd>(y, A_.rows()) = ldlt_.solve(Eigen::Map<const Eigen::VectorXd>(x, A_.rows()));
}

SparseMatrix sparse_stiffness(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t) {
  if (t.size() != static_cast<Eigen::Index>(model.elements.size()))
    throw std::logic_error("sparse_stiffness: prestress vector size does not match the element count");
  Triplets trip;
  for (size_t e = 0; e < model.elements.size(); ++e) {
    const double te = t[static_cast<Eigen::Index>(e)];
    const auto& path = model.elements[e].path;
    for (size_t s = 1; s < path.size(); ++s) {  // Table 1 step 5: (t / l)(I - e e^T) on [+ -; - +]
      const int a = path[s - 1], b = path[s];
      const Eigen::Vector3d d = model.nodes[b].xyz - model.nodes[a].xyz;
      const double l = d.norm();
      const Eigen::Vector3d u = d / l;
      const Eigen::Matrix3d k = (te / l) * (Eigen::Matrix3d::Identity() - u * u.transpose());
      add_block(trip, dofs, a, a, k);
      add_block(trip, dofs, b, b, k);
      add_block(trip, dofs, a, b, -k);
      add_block(trip, dofs, b, a, -k);
    }
    // Table 1 steps 2-4: EA / l0 g g^T over the element's nodes.
    const double ka = axial(model, static_cast<int>(e), te);
    const auto g = node_gradients(model, static_cast<int>(e));
    for (const auto& [a, ga] : g)
      for (const auto& [b, gb] : g) add_block(trip, dofs, a, b, ka * ga * gb.transpose());
  }
  return from_triplets(dofs.count, dofs.count, trip);
}

SparseMatrix sparse_equilibrium_matrix(const Model& model, const DofMap& dofs) {
  Triplets trip;
  for (size_t e = 0; e < model.elements.size(); ++e) {
    const auto& path = model.elements[e].path;
    for (size_t s = 1; s < path.size(); ++s) {  // a unit tension pulls node a towards b and b towards a
      const int a = path[s - 1], b = path[s];
      const Eigen::Vector3d u = (model.nodes[b].xyz - model.nodes[a].xyz).normalized();
      for (int p = 0; p < 3; ++p) {
        if (dofs.dof[a][p] >= 0) trip.emplace_back(dofs.dof[a][p], static_cast<int>(e), u[p]);
        if (dofs.dof[b][p] >= 0) trip.emplace_back(dofs.dof[b][p], static_cast<int>(e), -u[p]);
      }
    }
  }
  return from_triplets(dofs.count, static_cast<int>(model.elements.size()), trip);
}

SparseMatrix sparse_force_sensitivity(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t) {
  const int ne = static_cast<int>(model.elements.size());
  if (t.size() != ne) throw std::logic_error("sparse_force_sensitivity: one prestress per element");
  Triplets trip;
  for (int e = 0; e < ne; ++e) {
    const double ka = axial(model, e, t[e]);
    for (const auto& [node, g] : node_gradients(model, e))
      for (int p = 0; p < 3; ++p)
        if (dofs.dof[node][p] >= 0 && g[p] != 0.0) trip.emplace_back(e, dofs.dof[node][p], ka * g[p]);
  }
  return from_triplets(ne, dofs.count, trip);
}

int eigenvalues_below(const SparseMatrix& A, double value) {
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(shifted(A, value));
  if (ldlt.info() != Eigen::Success) return -1;
  return static_cast<int>((ldlt.vectorD().array() < 0.0).count());
}

int modes_below(const Eigen::VectorXd& mass, const SparseMatrix& K, double omega2) {
  return eigenvalues_below(mass_normalized(mass, K), omega2);
}

ExtremeEigenvalues extreme_eigenvalues(const SparseMatrix& A) {
  ExtremeEigenvalues e;
  const int n = static_cast<int>(A.rows());
  if (n <= 60) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(A), Eigen::EigenvaluesOnly);
    e.min = eig.eigenvalues()[0];
    e.max = eig.eigenvalues()[n - 1];
    e.found = true;
    return e;
  }
  const int ncv = std::min(n, 40);
  Spectra::SparseSymMatProd<double> prod(A);
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> top(prod, 1, ncv);
  top.init();
  top.compute(Spectra::SortRule::LargestAlge, 10000, 1e-10);
  if (top.info() != Spectra::CompInfo::Successful) return e;
  e.max = top.eigenvalues()[0];
  // The lowest: shift-invert about a shift below every eigenvalue (found by
  // inertia: no negative pivot of A - sigma I), so that the eigenvalue
  // nearest the shift is the smallest. Just below zero when A is positive
  // definite; further down, a decade at a time, when it is not (Lanczos on A
  // itself converges too slowly on a cluster of near-zero modes).
  const double scale = std::max(A.diagonal().cwiseAbs().mean(), 1e-300);
  double sigma = -1e-8 * scale;
  for (int i = 0; i < 40 && eigenvalues_below(A, sigma) != 0; ++i) sigma *= 10.0;
  if (eigenvalues_below(A, sigma) != 0) return e;
  SparseShiftInvert op(A);
  Spectra::SymEigsShiftSolver<SparseShiftInvert> low(op, 1, ncv, sigma);
  low.init();
  low.compute(Spectra::SortRule::LargestMagn, 10000, 1e-10);
  if (low.info() != Spectra::CompInfo::Successful) return e;
  e.min = low.eigenvalues()[0];
  e.found = true;
  return e;
}

Modes lowest_modes(const Eigen::VectorXd& mass, const SparseMatrix& K, int count) {
  const int n = static_cast<int>(mass.size());
  if (count < 1 || count > n) throw std::logic_error("lowest_modes: mode count out of range");
  Modes m;
  if (n <= 60 || 2 * count + 2 > n) {  // small or most of the spectrum: the dense solver
    const Modes all = natural_modes(mass, Eigen::MatrixXd(K));
    m.omega2 = all.omega2.head(count);
    m.shapes = all.shapes.leftCols(count);
  } else {
    const SparseMatrix Kt = mass_normalized(mass, K);
    // A shift just below zero: K positive definite or not, Kt - sigma I factors
    // and the wanted eigenvalues are the ones nearest to it.
    const double scale = std::max(Kt.diagonal().cwiseAbs().mean(), 1e-300);
    const double sigma = -1e-8 * scale;
    SparseShiftInvert op(Kt);
    const int ncv = std::min(n, std::max(2 * count + 1, count + 20));
    Spectra::SymEigsShiftSolver<SparseShiftInvert> eig(op, count, ncv, sigma);
    eig.init();
    eig.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
    if (eig.info() != Spectra::CompInfo::Successful)
      throw std::runtime_error("the sparse eigenvalue solver did not converge on " + std::to_string(count) + " modes");
    m.omega2 = eig.eigenvalues();
    const Eigen::MatrixXd V = eig.eigenvectors();
    // Sign convention of the dense path's eigenvectors is arbitrary too; make
    // the largest entry of each shape positive so that results are reproducible.
    m.shapes = mass.cwiseSqrt().cwiseInverse().asDiagonal() * V;
    for (int j = 0; j < count; ++j) {
      Eigen::Index i;
      m.shapes.col(j).cwiseAbs().maxCoeff(&i);
      if (m.shapes(i, j) < 0.0) m.shapes.col(j) *= -1.0;
    }
  }
  m.frequencies_hz = m.omega2.unaryExpr([](double w2) { return std::sqrt(std::max(w2, 0.0)) / (2.0 * M_PI); });
  return m;
}

std::pair<double, double> sparse_rayleigh_coefficients(const Model& model, const Eigen::VectorXd& mass,
                                                       const SparseMatrix& K) {
  const Damping& d = model.damping;
  if (d.type != Damping::Type::None && !d.direct && d.by_modes) {
    const int need = std::min(static_cast<int>(mass.size()), std::max(d.modes[0], d.modes[1]));
    return rayleigh_from_modes(model, lowest_modes(mass, K, need).omega2);
  }
  return rayleigh_from_modes(model, Eigen::VectorXd());
}

}  // namespace tensegrity
