// Skinning of serial sections (thesis 3.4.2): corresponding vertices of
// adjacent sections are joined, two triangles per quad.
#pragma once

#include <adit/mesher.h>

namespace adit::skin {

class SkinMesher final : public Mesher {
 public:
  std::string id() const override { return "adit.mesher.skin"; }
  std::string name() const override { return "Skin"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  TriangleSurface mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                       Progress& progress) const override;
};

}  // namespace adit::skin
