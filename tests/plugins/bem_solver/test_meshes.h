// Exact test geometries built in code: icospheres and closed cylinders,
// oriented as excavations (right-hand normals point into the rock).
#pragma once

#include <adit/geometry.h>

#include <vector>

namespace adit::bem::test {

// Icosahedron subdivided `level` times, projected on the sphere:
// 10 * 4^level + 2 nodes.
TriangleSurface icosphere(double radius, int level, Vec3 centre = {});

// Class I geodesic sphere of frequency f (each icosahedron face split into
// f^2 triangles, projected): 10 f^2 + 2 nodes, any size between the levels.
TriangleSurface geodesic_sphere(double radius, int frequency, Vec3 centre = {});

// Cylinder along z from z0 to z1, `segments` around, rings spaced so the
// elements are near-equilateral, capped by fans at both ends.
TriangleSurface cylinder(double radius, double z0, double z1, int segments);

// Closed box [lo, hi] meshed on a grid of about `spacing` per side (each
// square split in two), normals out of the box: a stope.
TriangleSurface closed_box(Vec3 lo, Vec3 hi, double spacing);

// A sphere of radius 5 at the origin (geodesic, `frequency`) and a box
// stope 3 m beside it: element pairs from coincident to far apart, and
// blocks dense near and far and low-rank between the two.
std::vector<TriangleSurface> sphere_beside_stope(int frequency);

}  // namespace adit::bem::test
