#include "core/surface_writers/file_axes.h"

#include <utility>

namespace adit::core {

std::vector<TriangleSurface> in_file_axes(std::vector<TriangleSurface> surfaces,
                                          const FileAxisMapping& mapping) {
  if (is_identity(mapping)) return surfaces;
  const bool mirrored = mirrors(mapping);
  for (TriangleSurface& s : surfaces) {
    for (Vec3& v : s.vertices) v = to_file(mapping, v);
    // Same swap as the importers make, so a round trip restores each triangle.
    if (mirrored)
      for (Triangle& t : s.triangles) std::swap(t[1], t[2]);
  }
  return surfaces;
}

}  // namespace adit::core
