// Prints the time to build each meshing example from its recipe (meshers
// linked in, so plugin loading is not timed): best of five runs.
#include "core/mesh/excavation_builder.h"
#include "core/model/model_file.h"
#include "extrusion_mesher.h"
#include "quadtree_facer.h"
#include "skin_mesher.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace adit;

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? argv[1] : std::string(ADIT_SOURCE_DIR) + "/assets/examples";
  const core::MesherFactory meshers = [](const std::string& id) -> std::shared_ptr<const Mesher> {
    if (id == "adit.mesher.extrusion") return std::make_shared<extrusion::ExtrusionMesher>();
    if (id == "adit.mesher.skin") return std::make_shared<skin::SkinMesher>();
    if (id == "adit.mesher.quadtree_facer") return std::make_shared<facer::QuadtreeFacer>();
    throw Error("no mesher '" + id + "'");
  };
  int slow = 0;
  std::printf("%-18s %10s %10s %12s\n", "example", "triangles", "nodes", "best (ms)");
  for (const char* file : {"tunnel_ramp.adit", "stope.adit", "powerhouse.adit"}) {
    const core::Model model = core::load_model(folder + "/" + file);
    double best = 1e30;
    std::size_t triangles = 0, nodes = 0;
    for (int run = 0; run < 5; ++run) {
      SilentProgress progress;
      const auto start = std::chrono::steady_clock::now();
      triangles = nodes = 0;
      for (const auto& ex : model.excavations) {
        const core::ExcavationMesh m = core::build_excavation(model, ex, meshers, progress);
        triangles += m.surface.triangles.size();
        nodes += m.surface.vertices.size();
      }
      best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("%-18s %10zu %10zu %12.1f%s\n", file, triangles, nodes, best, best < 1000 ? "" : "  (over 1 s)");
    slow += best >= 1000;
  }
  std::printf("target: each example under 1000 ms; %d over\n", slow);
  return 0;
}
