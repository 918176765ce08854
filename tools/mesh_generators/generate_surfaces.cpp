// Writes the example surfaces and checks each is closed and outward
// (positive signed volume) before writing, so a wrong winding never lands
// in assets/.
#include "shapes.h"

#include "core/surface_writers/surface_writers.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

using namespace adit;

namespace {

double signed_volume(const TriangleSurface& s) {
  double v = 0;
  for (const Triangle& t : s.triangles)
    v += dot(s.vertices[t[0]], cross(s.vertices[t[1]], s.vertices[t[2]])) / 6.0;
  return v;
}

bool closed(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.count({edge.second, edge.first}) == 0 ||
        directed.at({edge.second, edge.first}) != 1)
      return false;
  return true;
}

void emit(const std::string& dir, const std::string& file, const TriangleSurface& s) {
  if (!closed(s) || signed_volume(s) <= 0) {
    std::fprintf(stderr, "%s: not closed and outward\n", file.c_str());
    std::exit(1);
  }
  core::write_surface_file(dir + "/" + file, {s});
  std::printf("%s: %zu nodes, %zu triangles, volume %.6f\n", file.c_str(), s.vertices.size(),
              s.triangles.size(), signed_volume(s));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: generate_surfaces OUTPUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  for (int level = 0; level <= 3; ++level)
    emit(dir, "icosphere_" + std::to_string(level) + ".obj", tools::icosphere(level, 1.0));
  // the unit sphere of assets/examples/sphere.adit (analytic Kirsch-type
  // solutions exist for it): level 3, 1280 triangles
  TriangleSurface sphere = tools::icosphere(3, 1.0);
  sphere.name = "sphere";
  emit(dir, "sphere.obj", sphere);
  emit(dir, "cylinder.obj", tools::closed_cylinder(1.0, 4.0, 16));
  const TriangleSurface b = tools::box(2.0, 1.0, 1.0, 0.5);
  emit(dir, "box.obj", b);
  emit(dir, "box.stl", b);
  emit(dir, "box.off", b);
  return 0;
}
