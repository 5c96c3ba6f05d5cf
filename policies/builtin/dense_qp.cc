#include "policies/builtin/dense_qp.h"

#include <Eigen/LU>
#include <algorithm>
#include <vector>

#include "common/error.h"

namespace locobench::policies::builtin {

DenseQpResult SolveDenseQp(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                           const Eigen::VectorXd& b, const Eigen::VectorXd& x0, int max_iterations) {
  const Eigen::Index n = P.rows(), m = A.rows();
  LOCO_DEMAND(P.cols() == n && q.size() == n && A.cols() == n && b.size() == m && x0.size() == n,
              "QP dimensions disagree");
  constexpr double kStep = 1e-12, kMultiplier = 1e-10, kDirection = 1e-14;
  DenseQpResult r;
  r.x = x0;
  std::vector<Eigen::Index> working;
  for (r.iterations = 0; r.iterations < max_iterations; ++r.iterations) {
    // The step p to the minimum over the working set's constraints held as equalities, and their multipliers:
    // [P  −A_Wᵀ; A_W  0] [p; λ] = [−(P x + q); 0].
    const Eigen::Index w = static_cast<Eigen::Index>(working.size());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + w, n + w);
    kkt.topLeftCorner(n, n) = P;
    for (Eigen::Index k = 0; k < w; ++k) {
      kkt.block(0, n + k, n, 1) = -A.row(working[static_cast<size_t>(k)]).transpose();
      kkt.block(n + k, 0, 1, n) = A.row(working[static_cast<size_t>(k)]);
    }
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + w);
    rhs.head(n) = -(P * r.x + q);
    const Eigen::VectorXd solution = kkt.partialPivLu().solve(rhs);
    const Eigen::VectorXd p = solution.head(n);
    if (p.lpNorm<Eigen::Infinity>() < kStep) {
      // At the working set's minimum: optimal unless a constraint's multiplier says it should be let go.
      Eigen::Index drop = -1;
      double most_negative = -kMultiplier;
      for (Eigen::Index k = 0; k < w; ++k) {
        if (solution[n + k] < most_negative) most_negative = solution[n + k], drop = k;
      }
      if (drop < 0) {
        r.converged = true;
        break;
      }
      working.erase(working.begin() + drop);
      continue;
    }
    // As far along p as the constraints outside the working set allow; the first one reached joins it.
    double alpha = 1.0;
    Eigen::Index blocking = -1;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (std::find(working.begin(), working.end(), i) != working.end()) continue;
      const double rate = A.row(i).dot(p);
      if (rate >= -kDirection) continue;
      const double t = std::max(0.0, (b[i] - A.row(i).dot(r.x)) / rate);
      if (t < alpha) alpha = t, blocking = i;
    }
    r.x += alpha * p;
    if (blocking >= 0) working.push_back(blocking);
  }
  return r;
}

}  // namespace locobench::policies::builtin
