// Discrete filled contours: triangles split exactly at contour levels, each
// piece lying wholly in one band, and contour lines at the levels. The
// pieces keep the true value at every corner (the level itself where a
// piece edge crosses one), so probing a band plot gives the stress, not a
// band midpoint; the host's colour mapping draws each band in one colour.
// Shared by the wall-contour and cutting-plane displays.
#pragma once

#include <adit/render_geometry.h>

#include <utility>
#include <vector>

namespace adit::viz {

// count bands between min and max: levels[0] = min ... levels[count] = max.
// Values below min fall in band 0 and above max in the last band.
class ContourLevels {
 public:
  ContourLevels(double min, double max, int count);  // throws adit::Error if count < 1 or max < min
  int count() const { return static_cast<int>(levels_.size()) - 1; }
  const std::vector<double>& levels() const { return levels_; }
  int band_of(double value) const;
  // A band's middle value (the colour a banded mapping gives the band).
  double band_value(int band) const { return 0.5 * (levels_[band] + levels_[band + 1]); }

 private:
  std::vector<double> levels_;
};

// A triangle corner as the contouring sees it.
struct ContourVertex {
  Vec3 position;
  Vec3 normal;
  double value;
};

// Appends the pieces of the triangle that lie in each band to `out` (which
// gets positions, normals, the true scalars and indices), fan-triangulated:
// all corners of a piece lie within one band.
void append_banded_triangle(const ContourVertex (&corner)[3], const ContourLevels& levels, RenderMesh& out);

// Appends to `out` the segments (2 indices each, scalar = level) where the
// linear interpolant over the triangle crosses each level.
void append_contour_segments(const ContourVertex (&corner)[3], const ContourLevels& levels, RenderMesh& out);

// Smallest and largest finite value; {0, 1} when there is none.
std::pair<double, double> finite_range(const std::vector<double>& values);

}  // namespace adit::viz
