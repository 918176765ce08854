// The "adit.visualizer.cutting_plane" visualizer: one or more planes of any orientation
// through a grid result, with discrete contour bands or smooth colours.
// Given the solution (FieldVisualizer), a plane follows the walls exactly
// and is valued at its own vertices (exact_section.h); otherwise, or with
// evaluation=grid (fast, for sweeping), it is sampled from the grid.
#pragma once

#include <adit/visualizer.h>

namespace adit::cutting_plane {

class CuttingPlaneVisualizer : public FieldVisualizer {
 public:
  std::string id() const override { return "adit.visualizer.cutting_plane"; }
  std::string name() const override { return "Cutting planes"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
  RenderGeometry build(const VisualInput& input, const Solution& solution, const ParamValues& params,
                       Progress& progress) const override;

 private:
  RenderGeometry build_planes(const VisualInput& input, const Solution* solution, const ParamValues& params,
                              Progress& progress) const;
};

}  // namespace adit::cutting_plane
