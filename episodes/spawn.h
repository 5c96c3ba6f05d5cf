// Where an episode starts: the robot's default pose at its spawn height over the terrain, with the initial
// randomisation (yaw, joint noise, position noise) drawn from the episode's generator, raised so that no foot starts
// inside the ground.
#pragma once

#include <Eigen/Core>

#include "common/random.h"
#include "episodes/episode_setup.h"
#include "sim/world.h"

namespace locobench::episodes {

// Draws, in this order: yaw, x noise, y noise, one noise value per joint (the order is part of the results).
sim::InitialState DrawInitialState(const robots::RobotModel& model, const terrains::Heightfield* terrain,
                                   const Eigen::Vector2d& spawn_xy_m, const InitialRandomisation& init, Rng* rng);

// Raises a spawn pose so that no foot starts lower above the terrain under it than it would on flat ground: a foot
// spawned inside a bump is caught under the heightfield's surface (Bullet's sphere-triangle test flips the normal once
// the centre is below the triangle; a foot deeper than its radius gets no contact at all) and stays trapped for the
// whole episode. On flat ground, and wherever the terrain under every foot is no higher than under the base, the pose
// is unchanged.
void LiftSpawnAboveTerrain(const robots::RobotModel& model, const terrains::Heightfield* terrain,
                           sim::InitialState* initial);

}  // namespace locobench::episodes
