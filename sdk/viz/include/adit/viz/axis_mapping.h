// Axis mapping and unit scale between a file's frame and the model frame
// (model: x = east, y = north, z = up, metres). A mapping is written as the
// file axis that becomes each model axis, e.g. "y x -z" for a file with
// x = north, y = east, z = down, or as the world direction of each file axis,
// "north,east,down". The text is parsed by <adit/viz/axes.h>, the same code
// the exporters use, so an export and an import with one text round-trip.
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>

#include <array>
#include <string>

namespace adit::viz {

class AxisMapping {
 public:
  AxisMapping() = default;  // identity, scale 1
  // Parses "x y z", "y,x,-z", "+y -x z" or "north,east,down"; throws
  // adit::Error naming the text.
  static AxisMapping parse(const std::string& text, double scale = 1.0);

  Vec3 to_model(Vec3 file_point) const;
  Vec3 to_file(Vec3 model_point) const;  // inverse, for writers
  // True when the mapping is a reflection: triangle windings must then be
  // reversed so normals keep pointing the same physical way.
  bool mirrors() const;
  bool is_identity() const;

 private:
  adit::FileAxisMapping axes_;
  double scale_ = 1.0;
};

// Metres per unit for "m", "mm", "cm", "km", "in", "ft", "yd", "mi", "us-ft".
// Throws adit::Error for anything else.
double metres_per_unit(const std::string& unit);

// Applies the mapping to a surface in place (vertices and winding).
void map_surface(TriangleSurface& surface, const AxisMapping& mapping);

}  // namespace adit::viz
