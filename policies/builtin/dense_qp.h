// A small dense strictly convex QP, min ½ xᵀP x + qᵀx subject to A x ≥ b, solved exactly by the primal active-set
// method (Nocedal & Wright, Numerical Optimization, 2nd ed., Algorithm 16.3) from a feasible start. The stance forces
// of a few feet (≤ 12 variables, ≤ 44 rows) need no more; an active-set method, unlike a first-order one, also
// settles the directions of P's smallest curvature (the regularisation λ ~ 1e-4 of the force split), and it keeps
// the controller deterministic and free of a QP library.
#pragma once

#include <Eigen/Core>

namespace locobench::policies::builtin {

struct DenseQpResult {
  Eigen::VectorXd x;
  int iterations = 0;
  bool converged = false;  // false: the iteration cap was reached; x is feasible and better than the start
};

// P symmetric positive definite; x0 must satisfy A x0 ≥ b. Tolerances suit a problem of unit magnitude.
DenseQpResult SolveDenseQp(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                           const Eigen::VectorXd& b, const Eigen::VectorXd& x0, int max_iterations = 100);

}  // namespace locobench::policies::builtin
