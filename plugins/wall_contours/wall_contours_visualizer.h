// The "adit.visualizer.wall_contours" visualizer: a scalar contoured on the excavation
// surfaces, as discrete filled bands or smoothly, with optional lines.
#pragma once

#include <adit/visualizer.h>

namespace adit::wall_contours {

class WallContoursVisualizer : public Visualizer {
 public:
  std::string id() const override { return "adit.visualizer.wall_contours"; }
  std::string name() const override { return "Wall contours"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::wall_contours
