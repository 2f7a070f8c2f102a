// The linear effect of actuators on the structure about its prestressed
// configuration: the columns of L2 in eq. 4 (force on the free DOFs per unit
// input) and the direct change of element forces a rest-length input makes.
//
// A nodal force u (N) at a node along d: the column is d on the node's free axes.
// A rest-length change u (m) of a member, or of a clustered cable's total rest
// length (one force over frictionless pulleys): its force t = EA (l - l0 - u)
// / (l0 + u) changes by dt/du = -EA l / l0^2 at fixed geometry, so the
// equivalent external force is -g dt/du u, g = d(length)/dq (a shortening,
// u < 0, pulls the element's nodes together).
#pragma once

#include "solver/mechanics/mechanics.hpp"
#include "solver/model/actuator.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace tensegrity {

struct Actuation {
  Eigen::MatrixXd patterns;     // n x m: force on the free DOFs per unit input
  Eigen::MatrixXd force_change; // elements x m: element force change per unit input at fixed geometry
};

// The same for many actuators (a model's candidates): a column has the few
// entries of one node's or one element's DOFs, so a structure of 10,000 DOFs
// and thousands of candidates keeps megabytes, not gigabytes.
struct SparseActuation {
  Eigen::SparseMatrix<double> patterns;      // n x m
  Eigen::SparseMatrix<double> force_change;  // elements x m
};

// prestress: element forces the linearization is about (Mechanics::prestress).
SparseActuation sparse_linear_actuation(const Model& model, const DofMap& dofs, const Eigen::VectorXd& prestress,
                                        const ActuatorSet& actuators);
Actuation linear_actuation(const Model& model, const DofMap& dofs, const Eigen::VectorXd& prestress,
                           const ActuatorSet& actuators);

// dt/du of a rest-length actuator on element e carrying force t: -EA l / l0^2.
double rest_length_force_rate(const Model& model, int e, double t);

}  // namespace tensegrity
