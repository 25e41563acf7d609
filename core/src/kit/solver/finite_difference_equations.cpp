#include "varplan/kit/solver/finite_difference_equations.h"

#include <algorithm>
#include <stdexcept>

namespace varplan {

FdeLayout::FdeLayout(const BoundaryValueProblem& problem)
    : n_(problem.stateSize()), m_(static_cast<int>(problem.mesh().size())) {
  if (m_ < 2) throw std::invalid_argument("FdeLayout: a mesh needs at least 2 points");
  index_.assign(static_cast<std::size_t>(n_ * m_), -1);
  std::vector<bool> fixed_first(static_cast<std::size_t>(n_), false),
      fixed_last(static_cast<std::size_t>(n_), false);
  for (int i : problem.fixedAtStart()) fixed_first.at(static_cast<std::size_t>(i)) = true;
  for (int i : problem.fixedAtEnd()) fixed_last.at(static_cast<std::size_t>(i)) = true;
  for (int k = 0; k < m_; ++k) {
    for (int i = 0; i < n_; ++i) {
      const bool fixed = (k == 0 && fixed_first[i]) || (k == m_ - 1 && fixed_last[i]);
      if (!fixed) index_[static_cast<std::size_t>(k * n_ + i)] = unknowns_++;
    }
  }
  equations_ = n_ * (m_ - 1);
  // Equation block k (rows n(k-1) .. nk-1) touches the unknowns of points k-1 and k.
  for (int k = 1; k < m_; ++k) {
    int first = unknowns_, last = -1;
    for (int i = 0; i < 2 * n_; ++i) {
      const int column = index_[static_cast<std::size_t>((k - 1) * n_ + i)];
      if (column >= 0) {
        first = std::min(first, column);
        last = std::max(last, column);
      }
    }
    if (last < 0) continue;
    const int row_first = n_ * (k - 1), row_last = n_ * k - 1;
    lower_ = std::max(lower_, row_last - first);
    upper_ = std::max(upper_, last - row_first);
  }
}

Eigen::VectorXd FdeLayout::pack(const Eigen::MatrixXd& Z) const {
  Eigen::VectorXd x(unknowns_);
  for (int k = 0; k < m_; ++k) {
    for (int i = 0; i < n_; ++i) {
      const int u = index(k, i);
      if (u >= 0) x[u] = Z(i, k);
    }
  }
  return x;
}

Eigen::MatrixXd FdeLayout::unpack(const Eigen::VectorXd& x, const Eigen::MatrixXd& fixed) const {
  Eigen::MatrixXd Z = fixed;
  for (int k = 0; k < m_; ++k) {
    for (int i = 0; i < n_; ++i) {
      const int u = index(k, i);
      if (u >= 0) Z(i, k) = x[u];
    }
  }
  return Z;
}

Eigen::VectorXd fdeResidual(const BoundaryValueProblem& problem, const Eigen::MatrixXd& Z) {
  const Eigen::VectorXd& u = problem.mesh();
  const int n = problem.stateSize();
  const int m = static_cast<int>(u.size());
  Eigen::VectorXd residual(n * (m - 1));
  std::vector<Eigen::VectorXd> mids;
  mids.reserve(static_cast<std::size_t>(std::max(m - 1, 0)));
  for (int k = 1; k < m; ++k) mids.push_back(0.5 * (Z.col(k) + Z.col(k - 1)));
  const std::vector<Eigen::VectorXd> g = problem.rhsAt(mids);
  for (int k = 1; k < m; ++k) {
    const double h = u[k] - u[k - 1];
    residual.segment(n * (k - 1), n) = Z.col(k) - Z.col(k - 1) - h * g[std::size_t(k - 1)];
  }
  return residual;
}

Eigen::SparseMatrix<double> fdeJacobian(const BoundaryValueProblem& problem, const FdeLayout& layout,
                                        const Eigen::MatrixXd& Z) {
  const Eigen::VectorXd& u = problem.mesh();
  const int n = problem.stateSize();
  const int m = static_cast<int>(u.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(2 * n * n * (m - 1)));
  for (int k = 1; k < m; ++k) {
    const double h = u[k] - u[k - 1];
    const Eigen::MatrixXd G = problem.rhsJacobian(0.5 * (Z.col(k) + Z.col(k - 1)));
    const int row0 = n * (k - 1);
    for (int side = 0; side < 2; ++side) {  // 0: z_{k-1}, 1: z_k
      const int point = k - 1 + side;
      const double identity = side == 0 ? -1.0 : 1.0;
      for (int j = 0; j < n; ++j) {
        const int column = layout.index(point, j);
        if (column < 0) continue;
        for (int i = 0; i < n; ++i) {
          const double value = (i == j ? identity : 0.0) - 0.5 * h * G(i, j);
          if (value != 0.0) entries.emplace_back(row0 + i, column, value);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> jacobian(layout.equations(), layout.unknowns());
  jacobian.setFromTriplets(entries.begin(), entries.end());
  return jacobian;
}

}  // namespace varplan
