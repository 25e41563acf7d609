#pragma once
/** \file
 * \brief The finite-difference equations (12)-(18) of a boundary value problem on its mesh.
 *
 * E_k = z_k - z_{k-1} - (u_k - u_{k-1}) g((z_k + z_{k-1}) / 2), k = 2..M (eq. 12, the
 * midpoint rule of eq. 11). The boundary conditions (17), (18) hold the fixed components
 * at their given values: they are not unknowns, so the unknowns are every other mesh
 * value, 2N(M-1) of them for the variational problem, as many as the equations.
 */
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "varplan/plugin/boundary_value_problem.h"

namespace varplan {

/** \brief Which mesh values are unknowns, and where each sits in the unknown vector. */
class FdeLayout {
 public:
  explicit FdeLayout(const BoundaryValueProblem& problem);

  int unknowns() const { return unknowns_; }
  int equations() const { return equations_; }
  /** \brief Unknown index of component i at mesh point k, or -1 if it is fixed. */
  int index(int k, int i) const { return index_[static_cast<std::size_t>(k * n_ + i)]; }
  /** \brief Lower and upper bandwidth of the Jacobian in this ordering. */
  int lowerBandwidth() const { return lower_; }
  int upperBandwidth() const { return upper_; }

  /** \brief The unknowns of a mesh solution Z (n x M). */
  Eigen::VectorXd pack(const Eigen::MatrixXd& Z) const;
  /** \brief A mesh solution: `fixed` with its unknowns replaced by x. */
  Eigen::MatrixXd unpack(const Eigen::VectorXd& x, const Eigen::MatrixXd& fixed) const;

 private:
  int n_, m_;
  int unknowns_ = 0, equations_ = 0, lower_ = 0, upper_ = 0;
  std::vector<int> index_;
};

/** \brief The residual of every equation E_k, k = 2..M, stacked in order (2N rows each). */
Eigen::VectorXd fdeResidual(const BoundaryValueProblem& problem, const Eigen::MatrixXd& Z);

/** \brief dE/dx: dE_k/dz_k = I - h/2 G, dE_k/dz_{k-1} = -I - h/2 G, G = dg/dz at the midpoint;
 *  columns of fixed values dropped. */
Eigen::SparseMatrix<double> fdeJacobian(const BoundaryValueProblem& problem, const FdeLayout& layout,
                                        const Eigen::MatrixXd& Z);

}  // namespace varplan
