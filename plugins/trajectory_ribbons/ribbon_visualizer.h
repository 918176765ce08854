// The "adit.visualizer.stress_ribbons" visualizer: stress trajectory ribbons seeded along a
// rake line (thesis section 4.4.5). Each ribbon follows the major principal
// direction, lies in the sigma1-sigma2 plane (width along sigma2, normal
// along sigma3) and is coloured by sigma1.
#pragma once

#include <adit/visualizer.h>

namespace adit::trajectory_ribbons {

class RibbonVisualizer : public Visualizer {
 public:
  std::string id() const override { return "adit.visualizer.stress_ribbons"; }
  std::string name() const override { return "Stress trajectory ribbons"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::trajectory_ribbons
