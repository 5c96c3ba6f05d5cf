// The perceptive trot's terrain reading on constructed terrains (a single step, a gap, a slope, stairs), without a
// simulator: foothold search, the highest terrain along a swing path, the ground plane, the lift-first swing that
// clears a step, and the swing floor under a foot that lags behind its trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "policies/builtin/perceptive_swing.h"
#include "policies/builtin/swing_trajectory.h"
#include "policies/builtin/terrain_perception.h"
#include "terrains/heightfield.h"
#include "test_terrains.h"

namespace locobench::policies::builtin {
namespace {

constexpr double kCell = 0.01;
constexpr double kBaseZ = 0.30;  // the base origin above world z = 0

// A 2 × 1 m field on 0.01 m cells about the origin with heights h(x, y).
terrains::Heightfield MakeField(const std::function<double(double, double)>& h) {
  return testing::MakeField(201, 101, kCell, Eigen::Vector2d(-1.0, -0.5), h);
}

// A step up of 0.15 m whose riser is the cell from x = 0.19 to 0.20.
terrains::Heightfield Step() {
  return MakeField([](double x, double) { return x >= 0.2 - 1e-9 ? 0.15 : 0.0; });
}

// A gap 0.10 m wide (x in [0.2, 0.3)) and 1 m deep.
terrains::Heightfield Gap(double width_m = 0.10) {
  return MakeField([=](double x, double) { return x >= 0.2 - 1e-9 && x < 0.2 + width_m - 1e-9 ? -1.0 : 0.0; });
}

TerrainQuery Query(const terrains::Heightfield& field, double yaw_rad = 0.0) {
  return TerrainQuery(&field, Eigen::Vector3d(0.0, 0.0, kBaseZ), yaw_rad);
}

TEST(FootholdSearch, KeepsTheTargetOnOpenGround) {
  const terrains::Heightfield step = Step();
  const Foothold f = SearchFoothold(Query(step), {-0.2, 0.05}, -kBaseZ, FootholdSearchParams{});
  EXPECT_TRUE(f.clear);
  EXPECT_EQ(f.p_H, Eigen::Vector2d(-0.2, 0.05));
}

TEST(FootholdSearch, MovesOffAStepEdgeToTheNearestClearSide) {
  const terrains::Heightfield step = Step();
  const FootholdSearchParams params;  // margin 0.05 m, search radius 0.10 m
  for (double x : {0.15, 0.17, 0.19, 0.20, 0.21, 0.23}) {
    for (double yaw : {0.0, 0.7}) {
      // The same world target seen from a base turned by yaw.
      const Eigen::Vector2d target_W(x, 0.0);
      const Eigen::Vector2d target_H(std::cos(yaw) * x, -std::sin(yaw) * x);
      const TerrainQuery terrain = Query(step, yaw);
      const Foothold f = SearchFoothold(terrain, target_H, -kBaseZ, params);
      ASSERT_TRUE(f.clear) << x;
      const Eigen::Vector2d p_W(std::cos(yaw) * f.p_H.x() - std::sin(yaw) * f.p_H.y(),
                                std::sin(yaw) * f.p_H.x() + std::cos(yaw) * f.p_H.y());
      // At least the margin from the riser's cell [0.19, 0.20] on whichever side, and no further than needed.
      EXPECT_TRUE(p_W.x() <= 0.19 - params.edge_margin_m + 1e-9 || p_W.x() >= 0.20 + params.edge_margin_m - 1e-9)
          << "x " << x << " yaw " << yaw << " -> " << p_W.transpose();
      EXPECT_LE((p_W - target_W).norm(), 0.07 + 1e-9) << x;
      // Touchdown height: the tread it stands on, never a point on the riser.
      const double z = terrain.SurfaceZ_H(f.p_H) + kBaseZ;
      EXPECT_TRUE(std::abs(z) < 1e-12 || std::abs(z - 0.15) < 1e-12) << z;
      EXPECT_LE(f.unevenness_m, params.max_edge_step_m);
    }
  }
  // Just past the riser the upper tread is nearer (0.04 m on the 0.02 m grid, against 0.08 m back down); just before
  // it, the lower one.
  const Foothold past = SearchFoothold(Query(step), {0.21, 0.0}, -kBaseZ, params);
  EXPECT_NEAR(past.p_H.x(), 0.25, 1e-9);
  EXPECT_NEAR(Query(step).SurfaceZ_H(past.p_H), 0.15 - kBaseZ, 1e-12);
  const Foothold before = SearchFoothold(Query(step), {0.18, 0.0}, -kBaseZ, params);
  EXPECT_NEAR(before.p_H.x(), 0.14, 1e-9);
  EXPECT_NEAR(Query(step).SurfaceZ_H(before.p_H), -kBaseZ, 1e-12);
}

TEST(FootholdSearch, StepsOutOfAGap) {
  const terrains::Heightfield gap = Gap();
  const TerrainQuery terrain = Query(gap);
  for (double x : {0.19, 0.22, 0.25, 0.28, 0.31}) {
    const Foothold f = SearchFoothold(terrain, {x, 0.0}, -kBaseZ, FootholdSearchParams{});
    ASSERT_TRUE(f.clear) << x;
    EXPECT_TRUE(f.p_H.x() <= 0.19 - 0.05 + 1e-9 || f.p_H.x() >= 0.30 + 0.05 - 1e-9) << x << " -> " << f.p_H.x();
    EXPECT_NEAR(terrain.SurfaceZ_H(f.p_H), -kBaseZ, 1e-12) << "touchdown on the rim, not in the gap";
  }
  // A gap wider than the search reaches: no clear foothold, and the fallback is the least bad candidate, which is
  // never at the bottom of the gap when the rim is within reach.
  const terrains::Heightfield wide = Gap(0.5);
  const Foothold f = SearchFoothold(Query(wide), {0.45, 0.0}, -kBaseZ, FootholdSearchParams{});
  EXPECT_FALSE(f.clear);
  const Foothold near_rim = SearchFoothold(Query(wide), {0.23, 0.0}, -kBaseZ, FootholdSearchParams{});
  EXPECT_TRUE(near_rim.clear);
  EXPECT_NEAR(near_rim.p_H.x(), 0.13, 1e-9);
}

TEST(HighestOnPath, SeesTheStepAndOnlyWithinTheFootsWidth) {
  const terrains::Heightfield step = Step();
  const TerrainQuery terrain = Query(step);
  EXPECT_NEAR(HighestOnPath(terrain, {0.0, 0.0}, {0.4, 0.0}, 0.02), 0.15 - kBaseZ, 1e-12);
  // Ending 0.03 m before the riser's foot: a 0.02 m sphere does not reach it.
  EXPECT_NEAR(HighestOnPath(terrain, {-0.2, 0.0}, {0.16, 0.0}, 0.02), -kBaseZ, 1e-12);
  // A 0.04 m one does.
  EXPECT_GT(HighestOnPath(terrain, {-0.2, 0.0}, {0.16, 0.0}, 0.04), -kBaseZ + 0.1);
  // Beside the path: a post 0.015 m to the side of a path along x is within a 0.02 m foot's width.
  const terrains::Heightfield post = MakeField([](double x, double y) {
    return std::abs(x) < 0.025 && std::abs(y - 0.015) < 0.0051 ? 0.1 : 0.0;
  });
  EXPECT_NEAR(HighestOnPath(Query(post), {-0.2, 0.0}, {0.2, 0.0}, 0.02), 0.1 - kBaseZ, 1e-12);
  EXPECT_NEAR(HighestOnPath(Query(post), {-0.2, -0.1}, {0.2, -0.1}, 0.02), -kBaseZ, 1e-12);
}

TEST(GroundPlane, RecoversASlopeAndTheMeanSlopeOfStairs) {
  const terrains::Heightfield slope = MakeField([](double x, double y) { return 0.2 * x - 0.1 * y + 0.05; });
  const GroundPlane plane = FitGroundPlane(Query(slope), {0.1, 0.0}, 0.6, 0.3);
  EXPECT_NEAR(plane.slope.x(), 0.2, 1e-9);
  EXPECT_NEAR(plane.slope.y(), -0.1, 1e-9);
  EXPECT_NEAR(plane.ZAt({0.0, 0.0}), 0.05 - kBaseZ, 1e-9);
  // Stairs of 0.1 m risers and 0.25 m treads: over a patch of whole treads the fitted slope is near rise / run.
  const terrains::Heightfield stairs = MakeField([](double x, double) { return 0.1 * std::floor(x / 0.25 + 1e-9); });
  const GroundPlane on_stairs = FitGroundPlane(Query(stairs), {0.0, 0.0}, 1.0, 0.3, 41, 3);
  EXPECT_NEAR(on_stairs.slope.x(), 0.4, 0.04);
  EXPECT_NEAR(on_stairs.slope.y(), 0.0, 1e-12);
}

// The body's reference at the top of a step down: while a front foot's planned foothold is on the lower tread, the
// plane through the feet's support tilts and drops at the front, where the terrain under the stance is still level.
TEST(SupportPlane, TiltsAsSoonAsAFrontFootholdIsBelowTheStep) {
  // Level at z = 0.15 up to the riser at x = 0.2, then 0 (the Step field reversed).
  const terrains::Heightfield drop = MakeField([](double x, double) { return x >= 0.2 - 1e-9 ? 0.0 : 0.15; });
  const double r = 0.02;
  // Rear feet at x = −0.25, front feet at 0.10 (still on the upper level).
  std::array<Eigen::Vector2d, 4> feet{Eigen::Vector2d(0.10, 0.1), Eigen::Vector2d(0.10, -0.1),
                                      Eigen::Vector2d(-0.25, 0.1), Eigen::Vector2d(-0.25, -0.1)};
  const GroundPlane level = FitSupportPlane(Query(drop), feet, r);
  EXPECT_NEAR(level.slope.norm(), 0.0, 1e-12);
  EXPECT_NEAR(level.ZAt({0.0, 0.0}), 0.15 - kBaseZ, 1e-12);
  // Both front footholds planned on the lower tread at x = 0.30: the plane falls by 0.15 over the 0.55 m.
  feet[0].x() = feet[1].x() = 0.30;
  const GroundPlane down = FitSupportPlane(Query(drop), feet, r);
  EXPECT_NEAR(down.slope.x(), -0.15 / 0.55, 1e-12);
  EXPECT_NEAR(down.slope.y(), 0.0, 1e-12);
  EXPECT_NEAR(down.ZAt({-0.25, 0.0}), 0.15 - kBaseZ, 1e-12);
  EXPECT_NEAR(down.ZAt({0.30, 0.0}), -kBaseZ, 1e-12);
  // One front foot only (a trot diagonal): the plane twists about the diagonal; its height at the centre of the feet
  // is the mean of the four supports.
  feet[1].x() = 0.10;
  const GroundPlane diagonal = FitSupportPlane(Query(drop), feet, r);
  EXPECT_NEAR(diagonal.z0, 0.75 * 0.15 - kBaseZ, 1e-12);
  EXPECT_LT(diagonal.slope.x(), 0.0);
  // A foot sphere whose rim reaches onto the upper level rests there: its support is the upper height.
  feet = {Eigen::Vector2d(0.205, 0.1), Eigen::Vector2d(0.205, -0.1), Eigen::Vector2d(-0.25, 0.1),
          Eigen::Vector2d(-0.25, -0.1)};
  EXPECT_NEAR(FitSupportPlane(Query(drop), feet, r).slope.norm(), 0.0, 1e-12);
}

TEST(LiftFirstSwing, LiftsThenMovesThenLands) {
  const LiftFirstTiming timing;
  const Eigen::Vector3d a(0.0, 0.0, -0.3), b(0.3, 0.05, -0.15);
  const double apex = -0.10;
  EXPECT_TRUE(LiftFirstSwingPosition(a, b, apex, timing, 0.0).isApprox(a));
  EXPECT_TRUE(LiftFirstSwingPosition(a, b, apex, timing, 1.0).isApprox(b));
  // Before xy_start the foot only rises. The rise (0.2 m) and the descent (0.05 m) share the 0.7 of the swing off the
  // apex as 4 : 1, but the descent keeps at least 0.15: the apex is held over [0.55, 0.85].
  const Eigen::Vector3d early = LiftFirstSwingPosition(a, b, apex, timing, 0.5 * timing.xy_start);
  EXPECT_TRUE(early.head<2>().isApprox(a.head<2>()));
  EXPECT_GT(early.z(), a.z());
  EXPECT_LT(LiftFirstSwingPosition(a, b, apex, timing, 0.54).z(), apex);
  EXPECT_DOUBLE_EQ(LiftFirstSwingPosition(a, b, apex, timing, 0.56).z(), apex);
  EXPECT_DOUBLE_EQ(LiftFirstSwingPosition(a, b, apex, timing, 0.84).z(), apex);
  EXPECT_LT(LiftFirstSwingPosition(a, b, apex, timing, 0.86).z(), apex);
  // Stepping down the same height the other way round mirrors it.
  EXPECT_NEAR(LiftFirstSwingPosition(b, a, apex, timing, 0.7).z(), LiftFirstSwingPosition(a, b, apex, timing, 0.3).z(),
              1e-12);
  // Velocity is the derivative of position, and zero at both ends.
  for (double tau = 0.01; tau < 0.99; tau += 0.01) {
    const double h = 1e-6;
    const Eigen::Vector3d numeric = (LiftFirstSwingPosition(a, b, apex, timing, tau + h) -
                                     LiftFirstSwingPosition(a, b, apex, timing, tau - h)) / (2.0 * h);
    EXPECT_LT((numeric - LiftFirstSwingVelocity(a, b, apex, timing, tau)).norm(), 1e-5) << tau;
  }
  EXPECT_LT(LiftFirstSwingVelocity(a, b, apex, timing, 0.0).norm(), 1e-12);
  EXPECT_LT(LiftFirstSwingVelocity(a, b, apex, timing, 1.0).norm(), 1e-12);
}

// Up and down the single step from every clear lift-off to every clear touchdown within a stride: the foot sphere
// never touches the terrain on the way, and it lands on the tread.
TEST(LiftFirstSwing, ClearsASingleStepUpAndDown) {
  const terrains::Heightfield step = Step();
  const TerrainQuery terrain = Query(step);
  const FootholdSearchParams search;
  const double r = 0.02, clearance = 0.04, min_lift = 0.06;
  const LiftFirstTiming timing;
  double least_gap = INFINITY;
  std::string worst;
  int swings = 0;
  for (int up = 0; up < 2; ++up) {
    for (double x0 = -0.25; x0 <= 0.45; x0 += 0.02) {
      for (double length : {0.10, 0.20, 0.30}) {
        const double x1 = up ? x0 + length : x0 - length;
        // Both ends as the controller has them: on clear footholds, the sphere's centre r above the terrain.
        const Eigen::Vector2d a_xy = SearchFoothold(terrain, {x0, 0.0}, -kBaseZ, search).p_H;
        const Eigen::Vector2d b_xy = SearchFoothold(terrain, {x1, 0.0}, -kBaseZ, search).p_H;
        const Eigen::Vector3d a(a_xy.x(), a_xy.y(), terrain.SurfaceZ_H(a_xy) + r);
        const Eigen::Vector3d b(b_xy.x(), b_xy.y(), terrain.SurfaceZ_H(b_xy) + r);
        const double apex = SwingApexZ(terrain, a, b, r, clearance, min_lift);
        EXPECT_GE(apex, HighestOnPath(terrain, a_xy, b_xy, r) + r + clearance - 1e-12);
        EXPECT_GE(apex, std::max(a.z(), b.z()) + min_lift - 1e-12);
        for (double tau = 0.0; tau <= 1.0; tau += 0.005) {
          const Eigen::Vector3d p = LiftFirstSwingPosition(a, b, apex, timing, tau);
          // The highest terrain under the sphere's disc against its lowest point: never below it, and where the disc
          // is over the riser, most of the clearance above it.
          double under = -INFINITY;
          for (double dx = -r; dx <= r + 1e-12; dx += 0.005) {
            under = std::max(under, terrain.SurfaceZ_H({p.x() + dx, 0.0}));
          }
          EXPECT_GE(p.z() - r - under, -1e-9) << "from " << a.transpose() << " to " << b.transpose() << " at " << tau;
          if (std::abs(p.x() - 0.195) <= r + 0.005 && p.z() - r - under < least_gap) {
            least_gap = p.z() - r - under;
            worst = "from " + std::to_string(a.x()) + " to " + std::to_string(b.x()) + " at tau " + std::to_string(tau);
          }
        }
        ++swings;
      }
    }
  }
  EXPECT_GT(swings, 100);
  // The lift-first profile keeps most of the clearance even where the foot starts next to the riser.
  EXPECT_GT(least_gap, 0.5 * clearance) << "least clearance " << least_gap << ", swing " << worst;
}

// A swing down a 0.15 m step (edge at x = 0.2) from a foot that stays behind, on the upper level: with
// swing_floor_m its target never goes below the terrain under the foot plus the floor, and without it the target goes
// down to the lower level while the foot is still above the upper one. A foot that follows its target ends the
// swing swing_floor_m above its foothold.
TEST(PerceptiveSwing, KeepsALaggingFootAboveTheGroundItHasNotLeft) {
  const terrains::Heightfield down = MakeField([](double x, double) { return x >= 0.2 - 1e-9 ? -0.15 : 0.0; });
  const TerrainQuery terrain = Query(down);
  constexpr double kRadius = 0.02, kFloor = 0.01;
  SwingStep step;
  step.terrain = &terrain;
  step.ground = FitGroundPlane(terrain, Eigen::Vector2d::Zero(), 0.6, 0.3);
  step.foot_z_offset_m = kRadius;  // the base at its desired height: a foot centre stands kRadius above the surface
  step.foot_radius_m = kRadius;
  step.dt_s = 0.005;
  step.swing_duration_s = 0.2;
  const Eigen::Vector2d liftoff(0.05, 0.0), raibert(0.35, 0.0);
  const double upper_z = -kBaseZ + kRadius, lower_z = -kBaseZ - 0.15 + kRadius;  // foot centres standing there

  auto swing = [&](double floor_m, bool foot_follows) {
    PerceptionParams params;
    params.swing_floor_m = floor_m;
    PerceptiveSwing foot;
    foot.LiftOff(liftoff);
    Eigen::Vector2d p_foot = liftoff;
    double lowest_behind = INFINITY;  // the lowest target while the foot is still over the upper level
    SwingTarget target;
    for (int k = 1; k <= 40; ++k) {
      const double tau = k / 40.0;
      target = foot.Step(step, params, raibert, tau, tau, p_foot);
      if (foot_follows) p_foot = target.p_H.head<2>();
      if (p_foot.x() < 0.2 - kRadius) lowest_behind = std::min(lowest_behind, target.p_H.z());
    }
    return std::make_pair(lowest_behind, target);
  };

  const auto [held, held_end] = swing(kFloor, false);
  EXPECT_NEAR(held, upper_z + kFloor, 1e-9);
  EXPECT_NEAR(held_end.p_H.z(), upper_z + kFloor, 1e-9);
  EXPECT_GE(held_end.v_H.z(), 0.0);
  const auto [free, free_end] = swing(0.0, false);
  EXPECT_NEAR(free_end.p_H.z(), lower_z, 1e-9);  // lowered onto the upper level's edge it has not passed
  EXPECT_LT(free, upper_z);
  const auto [followed, followed_end] = swing(kFloor, true);
  EXPECT_GT(followed, upper_z);  // the lift-first swing clears the edge on its own
  EXPECT_NEAR(followed_end.p_H.z(), lower_z + kFloor, 1e-9);
  EXPECT_NEAR(followed_end.p_H.x(), 0.35, 0.05);
}

}  // namespace
}  // namespace locobench::policies::builtin
