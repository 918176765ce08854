#include <adit/viz/contour_mesh.h>

#include <cmath>
#include <limits>

namespace adit::viz {
namespace {

Vec3 unit(Vec3 v) {
  const double length = std::sqrt(dot(v, v));
  return length > 0 ? (1.0 / length) * v : v;
}

}  // namespace

void contour_triangles(const ScalarTriangles& in, const ContourLevels& levels, ContourMode mode, RenderMesh& out,
                       RenderMesh* lines) {
  // Bands are built in scratch storage kept between calls and then copied
  // out at their exact size: growing fresh vectors on every refresh costs
  // more in reallocation and page faults than the contouring itself.
  thread_local RenderMesh scratch;
  RenderMesh& mesh = mode == ContourMode::Bands ? scratch : out;
  if (mode == ContourMode::Bands) {
    scratch.positions.clear();
    scratch.normals.clear();
    scratch.scalars.clear();
    scratch.indices.clear();
  }
  const bool one_normal = in.normals.size() == 1 && in.positions.size() != 1;
  auto normal_of = [&](std::uint32_t v) { return one_normal ? in.normals[0] : in.normals[v]; };
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> shared;  // input vertex -> output vertex (bands mode)
  if (mode == ContourMode::Smooth) {
    // The mesh itself: shared vertices, interpolated values.
    mesh.positions = in.positions;
    if (one_normal) mesh.normals.assign(in.positions.size(), in.normals[0]);
    else mesh.normals = in.normals;
    mesh.scalars.reserve(in.values.size());
    for (double v : in.values) mesh.scalars.push_back(static_cast<float>(v));
    mesh.indices.reserve(3 * in.triangle_count);
  } else {
    shared.assign(in.positions.size(), kNone);
    // About one shared vertex per input vertex plus the split pieces' own.
    mesh.positions.reserve(in.positions.size() + in.triangle_count / 2);
    mesh.normals.reserve(mesh.positions.capacity());
    mesh.scalars.reserve(mesh.positions.capacity());
    mesh.indices.reserve(3 * in.triangle_count + in.triangle_count / 2);
  }
  for (std::size_t t = 0; t < in.triangle_count; ++t) {
    const std::uint32_t* id = in.corners + 3 * t;
    ContourVertex corner[3];
    bool valid = true;
    for (int c = 0; c < 3; ++c) {
      corner[c] = {in.positions[id[c]], normal_of(id[c]), in.values[id[c]]};
      valid &= std::isfinite(corner[c].value);
    }
    if (!valid) continue;
    if (mode == ContourMode::Smooth) {
      mesh.indices.insert(mesh.indices.end(), id, id + 3);
    } else {
      const int band = levels.band_of(corner[0].value);
      if (band == levels.band_of(corner[1].value) && band == levels.band_of(corner[2].value)) {
        // Wholly inside one band, as most triangles of a smooth field are:
        // each corner keeps its own value, so it can be shared.
        for (int c = 0; c < 3; ++c) {
          if (shared[id[c]] == kNone) {
            shared[id[c]] = static_cast<std::uint32_t>(mesh.positions.size());
            mesh.positions.push_back(corner[c].position);
            mesh.normals.push_back(unit(corner[c].normal));
            mesh.scalars.push_back(static_cast<float>(corner[c].value));
          }
          mesh.indices.push_back(shared[id[c]]);
        }
      } else {
        append_banded_triangle(corner, levels, mesh);
      }
    }
    if (lines) append_contour_segments(corner, levels, *lines);
  }
  if (mode == ContourMode::Bands) {
    out.positions.assign(scratch.positions.begin(), scratch.positions.end());
    out.normals.assign(scratch.normals.begin(), scratch.normals.end());
    out.scalars.assign(scratch.scalars.begin(), scratch.scalars.end());
    out.indices.assign(scratch.indices.begin(), scratch.indices.end());
  }
}

}  // namespace adit::viz
