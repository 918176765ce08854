// The "adit.visualizer.isosurface" visualizer: isosurfaces of any grid scalar at several
// values, masked voxels handled by extrapolation into the openings.
#pragma once

#include <adit/visualizer.h>

namespace adit::marching_cubes {

class IsosurfaceVisualizer : public Visualizer {
 public:
  std::string id() const override { return "adit.visualizer.isosurface"; }
  std::string name() const override { return "Isosurfaces (marching cubes)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::marching_cubes
