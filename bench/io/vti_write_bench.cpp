// Writes a 128^3 grid as `adit solve` does (the fields of
// store_point_results: stress, displacement, sigma1..3 and their
// directions) around a spherical opening, binary and ASCII, and prints the
// time and size of each.   usage: vti_write_bench [N] [OUT_DIR]
#include "core/io/vtk_writer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

using namespace adit;

namespace {

Grid3D sample_grid(int n) {
  Grid3D g;
  g.name = "bench";
  g.dims = {n, n, n};
  g.origin = {4.5e5, 6.9e6, -800};  // mine coordinates
  g.spacing = {0.5, 0.5, 0.5};
  const std::size_t count = g.point_count();
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * count, 0.0)};
  Field disp{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * count, 0.0)};
  Field s[3] = {{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(count, 0.0)},
                {"sigma2", FieldKind::Scalar, "MPa", std::vector<double>(count, 0.0)},
                {"sigma3", FieldKind::Scalar, "MPa", std::vector<double>(count, 0.0)}};
  Field d[3] = {{"sigma1_direction", FieldKind::Vector, "", std::vector<double>(3 * count, 0.0)},
                {"sigma2_direction", FieldKind::Vector, "", std::vector<double>(3 * count, 0.0)},
                {"sigma3_direction", FieldKind::Vector, "", std::vector<double>(3 * count, 0.0)}};
  g.mask.assign(count, 0);
  const Vec3 centre = g.point(n / 2, n / 2, n / 2);
  const double a = 0.2 * n * g.spacing.x;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t p = g.index(i, j, k);
        const Vec3 x = g.point(i, j, k) - centre;
        const double r = norm(x);
        if (r < a) {
          g.mask[p] = 1;
          continue;
        }
        // The spherical opening's exact field under 10 MPa: realistic,
        // incompressible-looking doubles.
        const double q = std::pow(a / r, 3);
        const Vec3 u = (1.0 / r) * x;
        const double iso = 10 * (1 + 0.5 * q), radial = -15 * q;
        const double t[6] = {iso + radial * u.x * u.x, iso + radial * u.y * u.y, iso + radial * u.z * u.z,
                             radial * u.x * u.y, radial * u.y * u.z, radial * u.z * u.x};
        for (int c = 0; c < 6; ++c) stress.values[6 * p + c] = t[c];
        const Vec3 du = (1e-3 * q * a) * u;
        disp.values[3 * p] = du.x;
        disp.values[3 * p + 1] = du.y;
        disp.values[3 * p + 2] = du.z;
        s[0].values[p] = iso;
        s[1].values[p] = iso;
        s[2].values[p] = 10 * (1 - q);
        const Vec3 e1 = norm(Vec3{-u.y, u.x, 0}) > 1e-9 ? (1.0 / norm(Vec3{-u.y, u.x, 0})) * Vec3{-u.y, u.x, 0} : Vec3{1, 0, 0};
        const Vec3 e2 = cross(u, e1);
        const Vec3 axes[3] = {e1, e2, u};
        for (int m = 0; m < 3; ++m) {
          d[m].values[3 * p] = axes[m].x;
          d[m].values[3 * p + 1] = axes[m].y;
          d[m].values[3 * p + 2] = axes[m].z;
        }
      }
  g.fields.set(stress);
  g.fields.set(disp);
  for (Field& f : s) g.fields.set(f);
  for (Field& f : d) g.fields.set(f);
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 128;
  const std::filesystem::path dir = argc > 2 ? argv[2] : std::filesystem::temp_directory_path();
  const Grid3D grid = sample_grid(n);
  std::printf("vti write, %d^3 = %zu points, %zu fields (21 doubles a point)\n", n, grid.point_count(),
              grid.fields.fields.size());
  for (const auto& [name, encoding] : {std::pair{"binary (zlib)", core::VtkEncoding::Binary},
                                       std::pair{"ascii", core::VtkEncoding::Ascii}}) {
    const std::string path = (dir / (std::string("vti_write_bench_") + (encoding == core::VtkEncoding::Binary ? "binary" : "ascii") + ".vti")).string();
    const auto start = std::chrono::steady_clock::now();
    core::write_vti(path, grid, {}, encoding);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto bytes = std::filesystem::file_size(path);
    std::printf("  %-13s %7.2f s  %9.1f MB  %6.1f bytes/point\n", name, seconds, bytes / 1e6,
                static_cast<double>(bytes) / grid.point_count());
    std::filesystem::remove(path);
  }
  return 0;
}
