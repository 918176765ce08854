// Small vector and polyline helpers shared by the extrusion and skin
// meshers (and their tests): cleaning input, arc-length resampling that
// keeps corners, plane normals, and the tiling of stacked rings into
// triangles. Part of the SDK support library Adit::meshing.
#pragma once

#include <adit/geometry.h>

#include <cstddef>
#include <string>
#include <vector>

namespace adit::meshing {

// v / |v|; throws adit::Error naming `what` when |v| is zero or not finite.
Vec3 unit(Vec3 v, const std::string& what);
bool finite(Vec3 v);

// The polyline's points with non-finite coordinates rejected (adit::Error
// naming `what`), consecutive duplicates within `tolerance` dropped and, for
// a closed polyline, a repeated closing point dropped.
std::vector<Vec3> cleaned_points(const Polyline& line, double tolerance, const std::string& what);

// Length of the chain, including the closing segment when `closed`.
double chain_length(const std::vector<Vec3>& points, bool closed);

// Area-weighted (Newell) normal of a closed polygon; its length is twice the
// area. Zero for a degenerate polygon.
Vec3 newell_normal(const std::vector<Vec3>& points);

// Bounding-box diagonal of the points, used to make tolerances relative.
double extent(const std::vector<Vec3>& points);

// Resamples to about `spacing` by arc length. Vertices where the chain
// turns by more than `corner_deg` are kept (so are both ends of an open
// chain); between kept vertices points are spread evenly, round(L/spacing)
// segments (at least one). The points stay on the original chain. A closed
// chain without corners starts at its first vertex.
std::vector<Vec3> resample(const std::vector<Vec3>& points, bool closed, double spacing,
                           double corner_deg);

// Arc-length fraction of each vertex of a closed (or open) chain, from
// vertex 0; an open chain's last vertex is at 1.
std::vector<double> vertex_fractions(const std::vector<Vec3>& points, bool closed = true);

// Splits every segment longer than `spacing` into ceil(len/spacing) equal
// parts; original vertices are kept.
std::vector<Vec3> subdivide(const std::vector<Vec3>& points, bool closed, double spacing);

// Shortest and longest segment of a chain.
void segment_range(const std::vector<Vec3>& points, bool closed, double& shortest, double& longest);

// Tiles rings[r][k] (all rings the same size) two triangles per quad,
// choosing each quad's shorter diagonal. `closed_rings`: the last point of
// each ring joins the first. `flip` reverses every triangle. Ring r's node k
// becomes vertex r * ring_size + k.
TriangleSurface tile_rings(const std::vector<std::vector<Vec3>>& rings, bool closed_rings, bool flip);

}  // namespace adit::meshing
