// The "adit.visualizer.cutting_plane" visualizer: one or more planes of any orientation
// through a grid result, with discrete contour bands or smooth colours.
#pragma once

#include <adit/visualizer.h>

namespace adit::cutting_plane {

class CuttingPlaneVisualizer : public Visualizer {
 public:
  std::string id() const override { return "adit.visualizer.cutting_plane"; }
  std::string name() const override { return "Cutting planes"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::cutting_plane
