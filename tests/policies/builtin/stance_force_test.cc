// Ground-reaction force distribution and the leg-odometry velocity estimator.
#include <gtest/gtest.h>

#include "policies/builtin/stance_force.h"
#include "policies/builtin/velocity_estimator.h"

namespace locobench::policies::builtin {
namespace {

std::array<Eigen::Vector3d, 4> Feet(double x, double y, double z, double x_shift = 0.0) {
  return {Eigen::Vector3d(x + x_shift, y, z), Eigen::Vector3d(x + x_shift, -y, z), Eigen::Vector3d(-x + x_shift, y, z),
          Eigen::Vector3d(-x + x_shift, -y, z)};
}

TEST(StanceForce, FourFeetShareTheWeightEqually) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(0, 0, 120.0);
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, StanceForceParams{});
  for (const auto& fi : f) EXPECT_TRUE(fi.isApprox(Eigen::Vector3d(0, 0, 30.0), 1e-3)) << fi.transpose();
}

TEST(StanceForce, CentreOfMassAheadLoadsTheFrontFeet) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(0, 0, 100.0);
  // Feet shifted back by 0.05 m relative to the COM: the front feet are closer, they carry more.
  const auto f = DistributeStanceForces(w, Feet(0.2, 0.13, -0.3, -0.05), {1, 1, 1, 1}, StanceForceParams{});
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  const auto p = Feet(0.2, 0.13, -0.3, -0.05);
  for (int i = 0; i < 4; ++i) {
    total += f[static_cast<size_t>(i)];
    moment += p[static_cast<size_t>(i)].cross(f[static_cast<size_t>(i)]);
  }
  EXPECT_NEAR(total.z(), 100.0, 0.1);
  EXPECT_NEAR(moment.y(), 0.0, 0.05);
  EXPECT_GT(f[0].z(), f[2].z());
}

TEST(StanceForce, DiagonalPairCarriesTheWeightAndSwingFeetNothing) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(5.0, 0, 120.0);
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {0.0, 1.0, 1.0, 0.0}, StanceForceParams{});
  EXPECT_EQ(f[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(f[3], Eigen::Vector3d::Zero());
  EXPECT_NEAR(f[1].z() + f[2].z(), 120.0, 0.5);
  // Two feet cannot produce a moment about the line joining them: the fit trades a little of the force for it.
  EXPECT_NEAR(f[1].x() + f[2].x(), 5.0, 0.3);
}

TEST(StanceForce, ForcesStayInTheFrictionPyramid) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(200.0, 0, 100.0);  // asks for far more traction than μ allows
  StanceForceParams params;
  params.friction_coefficient = 0.5;
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, params);
  for (const auto& fi : f) {
    EXPECT_GE(fi.z(), 0.0);
    EXPECT_LE(std::abs(fi.x()), 0.5 * fi.z() + 1e-12);
    EXPECT_LE(std::abs(fi.y()), 0.5 * fi.z() + 1e-12);
  }
}

// Torque maps of a leg whose joints see τ = M f: here the knee (row 2) takes 0.2 N m per newton of f_z.
std::array<FootTorqueMap, 4> KneeLoadedByFz(double limit_nm) {
  std::array<FootTorqueMap, 4> maps;
  for (auto& m : maps) {
    m.tau_per_force << 0.0, 0.1, 0.0, -0.1, 0.0, 0.05, 0.0, 0.0, 0.2;
    m.upper_nm = Eigen::Vector3d(50.0, 50.0, limit_nm);
    m.lower_nm = -m.upper_nm;
  }
  return maps;
}

TEST(StanceForce, TorqueBoundedQpEqualsTheLeastSquaresWhenNoBoundIsReached) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(10.0, -4.0, 120.0);
  w.moment_H = Eigen::Vector3d(0.5, -1.0, 0.2);
  StanceForceParams qp;
  qp.torque_limit_fraction = 0.9;
  const auto maps = KneeLoadedByFz(100.0);  // 30 N on a foot: 6 N m, far from 90
  const auto expected = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, StanceForceParams{});
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, qp, &maps);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(f[static_cast<size_t>(i)].isApprox(expected[static_cast<size_t>(i)], 1e-3))
        << i << ": " << f[static_cast<size_t>(i)].transpose() << " vs " << expected[static_cast<size_t>(i)].transpose();
  }
}

TEST(StanceForce, AKneeAtItsLimitHandsLoadToTheOtherFeet) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(0, 0, 120.0);
  StanceForceParams qp;
  qp.torque_limit_fraction = 0.8;
  auto maps = KneeLoadedByFz(100.0);
  maps[2].upper_nm.z() = 5.0;  // the rear-left knee: 0.8 · 5 = 4 N m, so f_z ≤ 20 N (least squares gives 30)
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, qp, &maps);
  EXPECT_LE((maps[2].tau_per_force * f[2]).z(), 4.0 + 1e-9);
  EXPECT_NEAR(f[2].z(), 20.0, 1e-6);
  double total = 0.0;
  for (const auto& fi : f) total += fi.z();
  EXPECT_NEAR(total, 120.0, 0.5);  // the weight is still carried
  // by the others, so that the moments still balance: the diagonal partner (FR) takes as little, the other diagonal
  // (FL, RR) the rest (Σ f_z x = Σ f_z y = 0 on the rectangle).
  EXPECT_NEAR(f[1].z(), 20.0, 0.5);
  EXPECT_NEAR(f[0].z(), 40.0, 0.5);
  EXPECT_NEAR(f[3].z(), 40.0, 0.5);
  // Without the bound the same foot takes its even share.
  EXPECT_NEAR(DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, StanceForceParams{})[2].z(), 30.0, 0.1);
}

TEST(StanceForce, TorqueBoundedQpKeepsTheFrictionPyramid) {
  BodyWrench w;
  w.force_H = Eigen::Vector3d(200.0, 0, 100.0);
  StanceForceParams qp;
  qp.friction_coefficient = 0.5;
  qp.torque_limit_fraction = 1.0;
  const auto maps = KneeLoadedByFz(100.0);
  const auto f = DistributeStanceForces(w, Feet(0.19, 0.13, -0.3), {1, 1, 1, 1}, qp, &maps);
  for (const auto& fi : f) {
    EXPECT_GE(fi.z(), -1e-9);
    EXPECT_LE(std::abs(fi.x()), 0.5 * fi.z() + 1e-9);
    EXPECT_LE(std::abs(fi.y()), 0.5 * fi.z() + 1e-9);
  }
}

TEST(StanceForce, BodyPdCarriesTheWeightAndResistsTilt) {
  BodyPdGains gains;
  BodyPdInput in;
  in.mass_kg = 12.0;
  in.roll_rad = 0.1;
  in.pitch_rad = -0.05;
  const BodyWrench w = BodyPdWrench(gains, in);
  EXPECT_NEAR(w.force_H.z(), 12.0 * 9.81, 1e-9);
  EXPECT_LT(w.moment_H.x(), 0.0);
  EXPECT_GT(w.moment_H.y(), 0.0);
}

TEST(VelocityEstimator, StandingFeetGiveTheBaseVelocity) {
  // Body moving at v_B with ω_B; feet fixed in the world move at −(v_B + ω × p) relative to the base.
  const Eigen::Vector3d v_B(0.5, -0.2, 0.0), w_B(0.0, 0.0, 0.7);
  std::array<Eigen::Vector3d, 4> p = Feet(0.19, 0.13, -0.3), v;
  for (int i = 0; i < 4; ++i) v[static_cast<size_t>(i)] = -(v_B + w_B.cross(p[static_cast<size_t>(i)]));
  // A swinging foot with an arbitrary velocity is ignored.
  v[0] = Eigen::Vector3d(3.0, 3.0, 3.0);
  VelocityEstimator est;
  for (int k = 0; k < 50; ++k) est.Update(p, v, w_B, {0.0, 1.0, 1.0, 1.0}, 0.02);
  EXPECT_LT((est.v_B() - v_B).norm(), 1e-9);
}

}  // namespace
}  // namespace locobench::policies::builtin
