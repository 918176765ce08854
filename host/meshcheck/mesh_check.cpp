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
  SilentProgress progress;
  return check_mesh(surfaces, options, progress);
}

MeshCheckReport check_mesh(const std::vector<TriangleSurface>& surfaces, const MeshCheckOptions& options,
                           Progress& progress) {
  MeshCheckReport report;
  report.surface_count = surfaces.size();
  report.aspect_ratio_limit = options.max_aspect_ratio;
  for (const TriangleSurface& s : surfaces) {
    report.node_count += s.vertices.size();
    report.triangle_count += s.triangles.size();
  }
  // The linear checks are quick; the intersection test is most of the time.
  meshcheck::Usable usable;
  progress.report(0.0, "triangle shapes");
  meshcheck::check_quality(surfaces, options, report, usable);
  progress.check();
  progress.report(0.0, "edges");
  meshcheck::check_edges(surfaces, usable, options, report);
  progress.check();
  progress.report(0.0, "duplicate nodes");
  meshcheck::check_duplicate_nodes(surfaces, options, report);
  progress.check();
  if (options.check_intersections)
    meshcheck::check_intersections(surfaces, usable, options, report, progress);
  return report;
}

}  // namespace adit::core
