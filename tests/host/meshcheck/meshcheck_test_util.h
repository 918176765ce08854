// Test surfaces for the mesh checks: the exact assets, moved and scaled.
#pragma once

#include "surface_reader.h"

#include <adit/geometry.h>

#include <string>

namespace adit::core::test {

inline TriangleSurface asset_surface(const std::string& name) {
  SilentProgress progress;
  return surface_io::read_surface_file(std::string(ADIT_SOURCE_DIR) + "/assets/examples/surfaces/" + name,
                                       viz::AxisMapping(), progress)
      .surfaces.at(0);
}

inline TriangleSurface moved(TriangleSurface s, Vec3 offset, double scale = 1.0) {
  for (Vec3& v : s.vertices) v = scale * v + offset;
  return s;
}

}  // namespace adit::core::test
