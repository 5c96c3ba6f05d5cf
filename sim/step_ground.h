// Exact stepped ground (terrains::StepGeometry) as Bullet shapes, for sim/*.cc only: the two candidates of
// GroundShape::kStepMesh and kStepBoxes, filled into a HeightfieldGround (heightfield_ground_bullet.h).
#pragma once

#include "sim/heightfield_ground_bullet.h"
#include "terrains/step_geometry.h"

namespace locobench::sim {

// A btBvhTriangleMeshShape of the treads and risers (terrains::StepTops, StepRisers), every triangle wound so that
// its normal (v1 − v0) × (v2 − v0) points out of the solid, in world coordinates (the object sits at the origin).
void BuildStepMesh(const terrains::StepGeometry& steps, HeightfieldGround* ground);

// A btCompoundShape of one box per flat rectangle, from 1 m below the lowest cell up to the rectangle's height,
// with no collision margin (Bullet's default 4 cm would round every nosing).
void BuildStepBoxes(const terrains::StepGeometry& steps, HeightfieldGround* ground);

}  // namespace locobench::sim
