// Meshes the renderer makes itself (the axis-triad arrow) and simple test
// surfaces (a UV sphere, a box) for tests and the GUI's built-in demo.
#pragma once

#include <adit/geometry.h>
#include <adit/render_geometry.h>

namespace adit::render {

// An arrow from (0,0,0) to (0,0,1) along +z: shaft then cone, with normals.
RenderMesh arrow_mesh(int segments = 24);

// Closed, outward-facing (counter-clockwise seen from outside) surfaces.
TriangleSurface uv_sphere(Vec3 centre, double radius, int rings = 24, int segments = 48);
TriangleSurface box_surface(Vec3 min, Vec3 max);

}  // namespace adit::render
