#include "joint_block_preconditioner.h"

#include <stdexcept>
#include <string>

namespace varplan {

JointBlockPreconditioner::JointBlockPreconditioner(const FdeLayout& layout, int dof, int points)
    : row_slot_(static_cast<std::size_t>(layout.equations())),
      column_slot_(static_cast<std::size_t>(layout.unknowns())),
      rows_of_joint_(static_cast<std::size_t>(dof)),
      columns_of_joint_(static_cast<std::size_t>(dof)),
      blocks_(static_cast<std::size_t>(dof)) {
  const int n = 2 * dof;
  auto place = [](std::vector<Slot>& slots, std::vector<int>& of_joint, int index, int joint) {
    slots[static_cast<std::size_t>(index)] = {joint, static_cast<int>(of_joint.size())};
    of_joint.push_back(index);
  };
  for (int k = 0; k < points; ++k) {
    for (int i = 0; i < n; ++i) {
      const int joint = i % dof;
      const auto j = static_cast<std::size_t>(joint);
      if (k > 0) place(row_slot_, rows_of_joint_[j], n * (k - 1) + i, joint);  // equation block k
      if (const int column = layout.index(k, i); column >= 0)
        place(column_slot_, columns_of_joint_[j], column, joint);
    }
  }
  for (int joint = 0; joint < dof; ++joint) {
    const auto j = static_cast<std::size_t>(joint);
    if (rows_of_joint_[j].size() != columns_of_joint_[j].size()) {
      throw std::invalid_argument("krylov preconditioner: joint " + std::to_string(joint) + " has " +
                                  std::to_string(rows_of_joint_[j].size()) + " equations and " +
                                  std::to_string(columns_of_joint_[j].size()) + " unknowns");
    }
  }
  work_.resize(layout.unknowns());
}

bool JointBlockPreconditioner::setup(const Eigen::SparseMatrix<double>& jacobian) {
  std::vector<std::vector<Eigen::Triplet<double>>> entries(blocks_.size());
  for (int column = 0; column < jacobian.outerSize(); ++column) {
    const Slot c = column_slot_[static_cast<std::size_t>(column)];
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, column); it; ++it) {
      const Slot r = row_slot_[static_cast<std::size_t>(it.row())];
      if (r.joint == c.joint)
        entries[static_cast<std::size_t>(c.joint)].emplace_back(r.local, c.local, it.value());
    }
  }
  for (std::size_t j = 0; j < blocks_.size(); ++j) {
    const auto size = static_cast<Eigen::Index>(rows_of_joint_[j].size());
    Eigen::SparseMatrix<double> block(size, size);
    block.setFromTriplets(entries[j].begin(), entries[j].end());
    blocks_[j].compute(block);
    if (blocks_[j].info() != Eigen::Success) return false;
  }
  return true;
}

void JointBlockPreconditioner::solve(double* values) const {
  for (std::size_t j = 0; j < blocks_.size(); ++j) {
    const std::vector<int>& rows = rows_of_joint_[j];
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t l = 0; l < rows.size(); ++l) rhs[static_cast<Eigen::Index>(l)] = values[rows[l]];
    const Eigen::VectorXd z = blocks_[j].solve(rhs);
    const std::vector<int>& columns = columns_of_joint_[j];
    for (std::size_t l = 0; l < columns.size(); ++l) work_[columns[l]] = z[static_cast<Eigen::Index>(l)];
  }
  for (Eigen::Index i = 0; i < work_.size(); ++i) values[i] = work_[i];
}

}  // namespace varplan
