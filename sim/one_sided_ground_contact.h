// One-sided contacts between spheres (feet) and triangle ground (heightfields), for sim/*.cc only.
//
// Bullet's sphere–triangle test is two-sided: btSphereTriangleDetector flips the triangle's normal when the sphere's
// centre is behind it. A foot whose centre gets below the ground's surface within one physics step (a fast
// touchdown: a 2 cm foot at 6 m/s moves 3 cm per 5 ms step) is then pushed further down instead of out, and stays
// trapped under the surface for the rest of the episode, dragging the robot over. This was every trot fall of Ask1
// on rough ground (docs/trot.md). Ground made of a heightfield is a graph z = h(x, y), solid below its surface, so a
// contact that pushes a sphere into it is always this artefact; the callback turns it back: normal along the
// triangle's upward normal, depth from the sphere's lowest point to the surface.
//
// Exact stepped ground (a mesh of treads and vertical risers) is no graph of its triangles' planes: a riser's normal
// is horizontal, and a sphere resting on a tread next to the nosing has its centre behind the riser's plane without
// being inside anything. There the triangles are wound outward, and only face contacts (the centre projects inside
// the triangle, the one case where Bullet flips the normal) are turned back along the outward normal.
#pragma once

class btCollisionObject;

namespace locobench::sim {

enum class TriangleSides {
  kUpIsOut,       // heightfield triangles: the side with +z is outside, whatever the winding
  kWoundOutward,  // (v1 − v0) × (v2 − v0) points outside (exact step meshes)
};

// Marks `ground` so that its contacts with spheres are one-sided. Installs Bullet's global contact-added callback on
// first use (the callback is a pure function of the contact, so one for every world and thread is correct).
void MakeGroundContactsOneSided(btCollisionObject* ground, TriangleSides sides);

}  // namespace locobench::sim
