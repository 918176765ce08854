// Visualizers build render geometry (contours, cutting planes, isosurfaces,
// ribbons, glyphs) from datasets; they never call OpenGL.
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/progress.h>
#include <adit/render_geometry.h>

#include <vector>

namespace adit {

// What a visualizer may read; any member may be empty.
struct VisualInput {
  std::vector<TriangleSurface> surfaces;  // excavation walls with fields
  std::vector<Grid3D> grids;              // grid results
  std::vector<PointSet> point_sets;       // seismic events etc.
};

class ADIT_SDK_API Visualizer : public Component {
 public:
  virtual RenderGeometry build(const VisualInput& input, const ParamValues& params,
                               Progress& progress) const = 0;
};

}  // namespace adit
