#include "mesh_check_parts.h"

namespace adit::core {

bool MeshCheckReport::valid() const {
  return closed && inconsistent_edge_count == 0 && misoriented_surfaces.empty() &&
         intersecting_pair_count == 0 && degenerate_count == 0 && duplicate_count == 0 &&
         nonfinite_count == 0 && invalid_count == 0 && over_limit_count == 0 &&
         triangle_count > 0;
}

MeshCheckReport check_mesh(const std::vector<TriangleSurface>& surfaces,
                           const MeshCheckOptions& options) {
  MeshCheckReport report;
  report.surface_count = surfaces.size();
  report.aspect_ratio_limit = options.max_aspect_ratio;
  for (const TriangleSurface& s : surfaces) {
    report.node_count += s.vertices.size();
    report.triangle_count += s.triangles.size();
  }
  meshcheck::Usable usable;
  meshcheck::check_quality(surfaces, options, report, usable);
  meshcheck::check_edges(surfaces, usable, options, report);
  meshcheck::check_duplicate_nodes(surfaces, options, report);
  if (options.check_intersections) meshcheck::check_intersections(surfaces, usable, options, report);
  return report;
}

}  // namespace adit::core
