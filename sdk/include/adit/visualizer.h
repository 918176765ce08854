// Visualizers build render geometry (contours, cutting planes, isosurfaces,
// ribbons, glyphs) from datasets; they never call OpenGL.
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/progress.h>
#include <adit/render_geometry.h>
#include <adit/solver.h>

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

// SDK 2.1: a visualizer that can also evaluate the solution at its own
// points (a cutting plane's vertices right at the wall), where the grids'
// interpolation cannot resolve the gradient. The host finds it by
// dynamic_cast and calls this build whenever it holds the solution the
// input's results came from; without one it calls Visualizer::build, so
// that one must still work from the grids alone. The solution's stresses
// are the input's (same far field); Solution::evaluate marks points inside
// an opening with `inside`, and a point on a wall is rock.
class ADIT_SDK_API FieldVisualizer : public Visualizer {
 public:
  using Visualizer::build;
  virtual RenderGeometry build(const VisualInput& input, const Solution& solution, const ParamValues& params,
                               Progress& progress) const = 0;
};

}  // namespace adit
