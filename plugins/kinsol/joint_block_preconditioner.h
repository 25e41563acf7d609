#pragma once
/** \file
 * \brief A preconditioner for the finite-difference equations solved by Krylov iterations:
 *  the Jacobian's blocks that couple each joint with itself (its q and q' along the mesh),
 *  each factored apart, so one setup and one solve cost O(M N), not the band LU's O(M N^3).
 */
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

#include "varplan/kit/solver/finite_difference_equations.h"

namespace varplan {

class JointBlockPreconditioner {
 public:
  /** \param dof joints; the state at a mesh point is (q, q'), 2 dof components.
   *  \throws std::invalid_argument when a joint's block is not square (its fixed values
   *  are not one q at each end). */
  JointBlockPreconditioner(const FdeLayout& layout, int dof, int points);

  /** \brief Factors the joint blocks of J (equations x unknowns); false when one is singular. */
  bool setup(const Eigen::SparseMatrix<double>& jacobian);
  /** \brief Solves P z = r in place: r indexed by equation on entry, z by unknown on return. */
  void solve(double* values) const;

 private:
  struct Slot {
    int joint = -1;
    int local = -1;
  };
  std::vector<Slot> row_slot_, column_slot_;
  std::vector<std::vector<int>> rows_of_joint_, columns_of_joint_;
  std::vector<Eigen::SparseLU<Eigen::SparseMatrix<double>>> blocks_;
  mutable Eigen::VectorXd work_;
};

}  // namespace varplan
