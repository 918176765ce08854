// Checks that a rendered picture shows something: how many pixels differ
// from the background and where their centre of mass lies.
#pragma once

#include "render/image.h"

#include <cstdlib>

namespace adit::render::testing {

struct Coverage {
  double fraction = 0;        // of the pixels in the region
  double centre_x = 0, centre_y = 0;  // mean position of those pixels, 0..1
};

// A pixel of the region [x0, x1) x [y0, y1) counts as the object when any
// channel differs from the background at its row by more than `threshold`.
// The background is a vertical gradient, so it is sampled on each row just
// inside the region's left edge, which the pictures keep clear.
inline Coverage coverage(const Image& image, int x0, int y0, int x1, int y1, int threshold = 40) {
  Coverage c;
  long count = 0;
  double sx = 0, sy = 0;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* bg = image.pixel(x0 + 2, y);
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - bg[0]) > threshold || std::abs(p[1] - bg[1]) > threshold ||
          std::abs(p[2] - bg[2]) > threshold) {
        ++count;
        sx += x;
        sy += y;
      }
    }
  }
  const double area = double(x1 - x0) * double(y1 - y0);
  c.fraction = area > 0 ? count / area : 0;
  if (count > 0) {
    c.centre_x = sx / count / image.width;
    c.centre_y = sy / count / image.height;
  }
  return c;
}

}  // namespace adit::render::testing
