// Raibert foot placement against the seed's equations (2)–(4), written out by hand for given commands.
#include <gtest/gtest.h>

#include "policies/builtin/foot_placement.h"

namespace locobench::policies::builtin {
namespace {

TEST(FootPlacement, PhaseTerm) {
  EXPECT_DOUBLE_EQ(RaibertPhaseTerm(0.0), 0.5);    // touchdown
  EXPECT_DOUBLE_EQ(RaibertPhaseTerm(0.25), 0.0);   // mid-stance: under the hip
  EXPECT_DOUBLE_EQ(RaibertPhaseTerm(0.5), -0.5);   // lift-off
  EXPECT_DOUBLE_EQ(RaibertPhaseTerm(0.75), 0.0);   // mid-swing
}

TEST(FootPlacement, NominalStance) {
  const StanceShape s{0.3, 0.45, 0.02};
  EXPECT_TRUE(NominalFootPosition(s, 0).isApprox(Eigen::Vector2d(0.245, 0.15)));    // FL
  EXPECT_TRUE(NominalFootPosition(s, 1).isApprox(Eigen::Vector2d(0.245, -0.15)));   // FR
  EXPECT_TRUE(NominalFootPosition(s, 2).isApprox(Eigen::Vector2d(-0.205, 0.15)));   // RL
  EXPECT_TRUE(NominalFootPosition(s, 3).isApprox(Eigen::Vector2d(-0.205, -0.15)));  // RR
}

TEST(FootPlacement, Equations2To4ForGivenCommands) {
  const StanceShape s{0.3, 0.45, 0.0};
  const double W = 0.3, L = 0.45, f = 2.5;
  const VelocityCommand c{0.6, -0.2, 0.8};
  const std::array<double, 4> t{0.0, 0.5, 0.25, 0.9};  // remapped phases
  const auto p = RaibertFootTargets(s, c, f, t);
  // Per foot: x sign (front +), y sign (left +), φ.
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const double phi = std::abs(1.0 - 2.0 * t[static_cast<size_t>(i)]) - 0.5;
    // (3): Δp_y = φ v_y^cmd / f + φ v_y^yaw / f, v_y^yaw = ω_z L/2 (+ front, − rear).
    const double vy_yaw = sx[i] * c.yaw_rate_radps * L / 2.0;
    // (4): Δp_x = φ v_x^cmd / f + φ v_x^yaw / f, v_x^yaw = ω_z W/2 (− left, + right).
    const double vx_yaw = -sy[i] * c.yaw_rate_radps * W / 2.0;
    const double x = sx[i] * L / 2.0 + phi * c.vx_mps / f + phi * vx_yaw / f;
    const double y = sy[i] * W / 2.0 + phi * c.vy_mps / f + phi * vy_yaw / f;
    EXPECT_NEAR(p[static_cast<size_t>(i)].x(), x, 1e-12) << "foot " << i;
    EXPECT_NEAR(p[static_cast<size_t>(i)].y(), y, 1e-12) << "foot " << i;
  }
}

TEST(FootPlacement, PureCommandsMoveTheFeetTheRightWay) {
  const StanceShape s{0.3, 0.45, 0.0};
  const std::array<double, 4> touchdown{0.0, 0.0, 0.0, 0.0};
  // Forward: every foot lands ahead of its nominal position.
  auto fwd = RaibertFootTargets(s, {0.5, 0.0, 0.0}, 2.0, touchdown);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(fwd[static_cast<size_t>(i)].x() - NominalFootPosition(s, i).x(), 0.5 * 0.5 / 2.0, 1e-12);
  }
  // Turning left (ω_z > 0): the stance rotates counter-clockwise, front feet land further left, rear feet further
  // right, left feet further back, right feet further forward.
  auto yaw = RaibertFootTargets(s, {0.0, 0.0, 1.0}, 2.0, touchdown);
  auto d = [&](int i) { return Eigen::Vector2d(yaw[static_cast<size_t>(i)] - NominalFootPosition(s, i)); };
  EXPECT_GT(d(0).y(), 0.0);
  EXPECT_GT(d(1).y(), 0.0);
  EXPECT_LT(d(2).y(), 0.0);
  EXPECT_LT(d(3).y(), 0.0);
  EXPECT_LT(d(0).x(), 0.0);
  EXPECT_GT(d(1).x(), 0.0);
  EXPECT_LT(d(2).x(), 0.0);
  EXPECT_GT(d(3).x(), 0.0);
  // The offset is the rigid rotation ω ẑ × p_norm scaled by φ/f.
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d pn = NominalFootPosition(s, i);
    EXPECT_TRUE(d(i).isApprox(0.5 / 2.0 * Eigen::Vector2d(-pn.y(), pn.x()), 1e-12));
  }
}

TEST(FootPlacement, NeutralGainKeepsStanceFootStill) {
  // With gain k = d, the desired stance foot moves back at exactly the commanded speed: it stays put on the ground.
  const StanceShape s{0.3, 0.45, 0.0};
  const double f = 2.0, d = 0.5, v = 0.8;
  const double dt = 0.01;
  // Remapped phase over stance: t' = 0.5 t / d, t = f·time.
  const double t1 = 0.5 * (f * 0.05) / d, t2 = 0.5 * (f * (0.05 + dt)) / d;
  const Eigen::Vector2d o1 = RaibertOffset(s, 0, {v, 0.0, 0.0}, f, RaibertPhaseTerm(t1), d);
  const Eigen::Vector2d o2 = RaibertOffset(s, 0, {v, 0.0, 0.0}, f, RaibertPhaseTerm(t2), d);
  EXPECT_NEAR((o2.x() - o1.x()) / dt, -v, 1e-9);
}

}  // namespace
}  // namespace locobench::policies::builtin
