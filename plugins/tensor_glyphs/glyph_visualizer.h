// The "adit.visualizer.tensor_glyphs" visualizer: on a subsample of the grid, stress plates
// (long side along sigma1, short side sigma2, normal sigma3), stress arrows
// with an elliptical section (axes along sigma2 and sigma3), or displacement
// arrows; coloured by and scaled with magnitude.
#pragma once

#include <adit/visualizer.h>

namespace adit::tensor_glyphs {

class GlyphVisualizer : public Visualizer {
 public:
  std::string id() const override { return "adit.visualizer.tensor_glyphs"; }
  std::string name() const override { return "Stress and displacement glyphs"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::tensor_glyphs
