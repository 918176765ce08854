// Writes the files vtk_files_test.py reads with VTK's own readers and
// filters: a grid around a spherical opening (radius 1 m, hydrostatic far
// field 10 MPa) holding the exact elastic solution, the sphere's wall with
// its wall stress, and a visualizer polydata, each binary and ASCII.
//   usage: write_samples OUT_DIR
#include "core/io/vtk_writer.h"
#include "core/io/vtp_writer.h"

#include <adit/error.h>

#include <cmath>
#include <iostream>
#include <string>

using namespace adit;

namespace {

constexpr double kRadius = 1.0, kFarField = 10.0;

// Stress around a spherical cavity under hydrostatic pressure p, at x:
// sigma = p (1 + a^3 / (2 r^3)) I - (3 p a^3 / (2 r^3)) n n.
std::array<double, 6> sphere_stress(Vec3 x) {
  const double r = norm(x), k = std::pow(kRadius / r, 3);
  const Vec3 n = (1.0 / r) * x;
  const double iso = kFarField * (1 + 0.5 * k), radial = -1.5 * kFarField * k;
  return {iso + radial * n.x * n.x, iso + radial * n.y * n.y, iso + radial * n.z * n.z,
          radial * n.x * n.y,       radial * n.y * n.z,       radial * n.z * n.x};
}

Grid3D sphere_grid() {
  Grid3D g;
  g.name = "around sphere";
  g.dims = {25, 25, 25};
  g.origin = {-2.4, -2.4, -2.4};
  g.spacing = {0.2, 0.2, 0.2};
  const std::size_t n = g.point_count();
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * n, 0.0)};
  Field disp{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * n, 0.0)};
  Field s1{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)};
  Field s3{"sigma3", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)};
  g.mask.assign(n, 0);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t p = g.index(i, j, k);
        const Vec3 x = g.point(i, j, k);
        const double r = norm(x);
        if (r < kRadius) {
          g.mask[p] = 1;  // values stay 0, as the solver leaves them
          continue;
        }
        const auto t = sphere_stress(x);
        std::copy(t.begin(), t.end(), stress.values.begin() + 6 * p);
        const double k3 = std::pow(kRadius / r, 3);
        s1.values[p] = kFarField * (1 + 0.5 * k3);
        s3.values[p] = kFarField * (1 - k3);
        const Vec3 u = (1e-3 * k3) * x;
        disp.values[3 * p] = u.x;
        disp.values[3 * p + 1] = u.y;
        disp.values[3 * p + 2] = u.z;
      }
  g.fields.set(stress);
  g.fields.set(disp);
  g.fields.set(s1);
  g.fields.set(s3);
  return g;
}

// A latitude-longitude sphere of the opening's radius, normals outward.
TriangleSurface sphere_wall() {
  TriangleSurface s;
  s.name = "spherical chamber";
  const int rings = 12, segments = 24;
  s.vertices.push_back({0, 0, kRadius});
  for (int r = 1; r < rings; ++r)
    for (int q = 0; q < segments; ++q) {
      const double theta = M_PI * r / rings, phi = 2 * M_PI * q / segments;
      s.vertices.push_back(kRadius * Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  s.vertices.push_back({0, 0, -kRadius});
  auto at = [&](int r, int q) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (q % segments)); };
  const auto south = static_cast<std::uint32_t>(s.vertices.size() - 1);
  for (int q = 0; q < segments; ++q) {
    s.triangles.push_back({0, at(1, q), at(1, q + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      s.triangles.push_back({at(r, q), at(r + 1, q), at(r + 1, q + 1)});
      s.triangles.push_back({at(r, q), at(r + 1, q + 1), at(r, q + 1)});
    }
    s.triangles.push_back({at(rings - 1, q), south, at(rings - 1, q + 1)});
  }
  Field sigma1{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(s.vertices.size(), 1.5 * kFarField)};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (const Triangle& t : s.triangles) {
    const Vec3 c = (1.0 / 3.0) * (s.vertices[t[0]] + s.vertices[t[1]] + s.vertices[t[2]]);
    const auto v = sphere_stress(kRadius / norm(c) * c);
    stress.values.insert(stress.values.end(), v.begin(), v.end());
  }
  s.point_fields.set(sigma1);
  s.cell_fields.set(stress);
  return s;
}

RenderGeometry plane_geometry() {
  RenderGeometry g;
  g.scalar_name = "sigma1";
  g.scalar_unit = "MPa";
  g.scalar_min = 10;
  g.scalar_max = 15;
  RenderMesh m;
  m.positions = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  m.scalars = {15, 10.625f, 10.2f, 10.9f};
  m.indices = {0, 1, 2, 0, 2, 3};
  g.triangle_meshes.push_back(m);
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_samples OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  core::ResultMetadata meta;
  meta.model_name = "analytic sphere";
  meta.far_field = std::array<double, 6>{kFarField, kFarField, kFarField, 0, 0, 0};
  meta.solver_id = "analytic.sphere";
  meta.solver_settings = {{"radius", "1"}, {"pressure", "10"}};
  try {
    const Grid3D grid = sphere_grid();
    const std::vector<TriangleSurface> walls = {sphere_wall()};
    for (const auto& [suffix, encoding] : {std::pair{"binary", core::VtkEncoding::Binary},
                                           std::pair{"ascii", core::VtkEncoding::Ascii}}) {
      core::write_vti(dir + "/grid_" + suffix + ".vti", grid, meta, encoding);
      core::write_vtu(dir + "/walls_" + suffix + ".vtu", walls, meta, encoding);
      core::write_vtp_file(plane_geometry(), dir + "/plane_" + suffix + ".vtp", meta, encoding);
    }
  } catch (const Error& e) {
    std::cerr << "write_samples: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
