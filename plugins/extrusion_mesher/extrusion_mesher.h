// Extrusion and generalized extrusion (thesis 3.4.1): a contour swept along
// its plane normal by a distance, or along a 3D path polyline with the
// contour kept upright (see sweep_frames.h).
#pragma once

#include <adit/mesher.h>

namespace adit::extrusion {

class ExtrusionMesher final : public Mesher {
 public:
  std::string id() const override { return "adit.mesher.extrusion"; }
  std::string name() const override { return "Extrusion"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  TriangleSurface mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                       Progress& progress) const override;
};

}  // namespace adit::extrusion
