// The active-set QP on problems with known solutions: a box (the clamp of the unconstrained minimum), a half-space
// (the projection onto it), a start on a constraint that must be let go, and no active constraint (the linear solve).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "policies/builtin/dense_qp.h"

namespace locobench::policies::builtin {
namespace {

TEST(DenseQp, BoxGivesTheClampedMinimum) {
  // min ½‖x − a‖² over −1 ≤ x ≤ 1, as x ≥ −1 and −x ≥ −1.
  const Eigen::Vector3d a(2.0, -0.3, -5.0);
  Eigen::MatrixXd A(6, 3);
  A << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  const DenseQpResult r =
      SolveDenseQp(Eigen::Matrix3d::Identity(), -a, A, Eigen::VectorXd::Constant(6, -1.0), Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_TRUE(r.x.isApprox(Eigen::Vector3d(1.0, -0.3, -1.0), 1e-12)) << r.x.transpose();
}

TEST(DenseQp, HalfSpaceGivesTheProjection) {
  // min x² + y² subject to x + y ≥ 1, from (2, 3): (½, ½).
  Eigen::MatrixXd A(1, 2);
  A << 1.0, 1.0;
  const DenseQpResult r = SolveDenseQp(2.0 * Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), A,
                                       Eigen::VectorXd::Constant(1, 1.0), Eigen::Vector2d(2.0, 3.0));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
}

TEST(DenseQp, LetsGoOfAConstraintWhoseMultiplierIsNegative) {
  // min ½‖x − (1, −1)‖² subject to x ≥ 0, y ≥ 0, from the vertex (0, 0): y = 0 holds, x = 0 must be released.
  const DenseQpResult r = SolveDenseQp(Eigen::Matrix2d::Identity(), -Eigen::Vector2d(1.0, -1.0),
                                       Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 0.0, 1e-12);
}

TEST(DenseQp, WithoutActiveConstraintsItIsTheLinearSolve) {
  Eigen::Matrix3d P;
  P << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d q(1.0, -2.0, 0.5);
  const DenseQpResult r =
      SolveDenseQp(P, q, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(-100.0), Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.x.isApprox(P.ldlt().solve(-q), 1e-12)) << r.x.transpose();
}

}  // namespace
}  // namespace locobench::policies::builtin
