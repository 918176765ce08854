// Meshers (extrusion, skinning, facing) turn polylines into a triangle
// surface part of an opening. What the polylines mean is the mesher's own
// contract (a contour and a path; serial sections; face boundaries), stated
// in its description().
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/progress.h>

#include <vector>

namespace adit {

class ADIT_SDK_API Mesher : public Component {
 public:
  // Triangles oriented counter-clockwise seen from the rock.
  virtual TriangleSurface mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                               Progress& progress) const = 0;
};

}  // namespace adit
