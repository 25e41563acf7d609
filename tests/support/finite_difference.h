#pragma once
// Central differences, the one helper every derivative test uses.
#include <Eigen/Core>

namespace varplan::test {

/** df/dx at x for a scalar function of one variable. */
template <typename F>
double centralDerivative(F&& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

/** Column j: (f(x + h e_j) - f(x - h e_j)) / 2h, for a vector-valued f. */
template <typename F>
Eigen::MatrixXd centralJacobian(F&& f, const Eigen::VectorXd& x, double h) {
  Eigen::MatrixXd jacobian;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    const Eigen::VectorXd column = (f(plus) - f(minus)) / (2.0 * h);
    if (j == 0) jacobian.resize(column.size(), x.size());
    jacobian.col(j) = column;
  }
  return jacobian;
}

/** The gradient of a scalar f by central differences. */
template <typename F>
Eigen::VectorXd centralGradient(F&& f, const Eigen::VectorXd& x, double h) {
  return centralJacobian([&f](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, f(y)); }, x, h)
      .transpose();
}

}  // namespace varplan::test
