// Small impostor spheres hidden behind others, left out before drawing.
// A software renderer (llvmpipe) pays about half a microsecond to set up
// and bin each point whether or not any of its pixels survive the depth
// test, and a dense catalogue of 100,000 events seen from outside is
// several spheres deep on every pixel. Spheres drawn as plain points
// (kSphereVertex's SPHERE_LOD: a disc of the sphere's screen radius at one
// depth, its nearest) are rasterised here, nearest first, into a depth
// buffer of the pixels each disc certainly covers; a point whose every
// pixel is already covered by a nearer one cannot change the picture and
// is dropped. The test is conservative: discs shrink and footprints grow
// by a tenth of a pixel, depths must be nearer by a margin, and spheres
// near the point/sprite boundary, transparent layers, multisampled frames
// (where a point's coverage of each sample is the driver's to decide) or
// points whose centre is off the screen are always kept. The frames that
// must be quick are the moving ones, drawn at one sample a pixel.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace adit::render {

// Where kSphereVertex puts a sphere of view-space centre `c` and radius
// `r`: the centre of its exact screen rectangle (pixels from the bottom
// left), half the rectangle's larger side (pixels), and the view-space
// distance of its nearest point. radius 0: not drawn (the eye inside it).
struct SphereOnScreen {
  glm::vec2 centre{0.0f};
  float radius = 0.0f;
  float depth = 0.0f;  // -z of the nearest point (orthographic: of centre + r)
  float ndc_depth = 0.0f;
};
SphereOnScreen sphere_on_screen(glm::vec3 c, float r, const glm::mat4& projection,
                                glm::vec2 viewport);

// How one frame draws its spheres (pixels of screen radius).
struct SphereFrame {
  glm::mat4 view{1.0f}, projection{1.0f};
  glm::vec2 viewport{1.0f};
  float point_radius = 2.0f;   // below: plain points
  float large_radius = 16.0f;  // from here: quads
  bool occlude = true;         // leave out hidden plain points (one sample a pixel only)
};

class SphereOcclusion {
 public:
  // `spheres`: 5 floats each (scene centre, radius, scalar). Writes to
  // `large` the 5 floats of the spheres of screen radius from
  // large_radius (drawn as quads) and, when `occlude`, to `shown` those of
  // every sphere except the plain points that nearer plain points hide,
  // in the input order. Returns how many were left out.
  std::size_t select(const std::vector<float>& spheres, const SphereFrame& frame,
                     std::vector<float>& shown, std::vector<float>& large);

 private:
  struct Candidate {
    SphereOnScreen on;
    std::uint32_t index;
  };
  std::vector<Candidate> sorted_;  // plain points that take part
  std::vector<Candidate> order_;   // the same, nearest bucket first
  std::vector<std::uint32_t> bucket_start_;
  std::vector<float> depth_;  // per pixel: the nearest certain cover
  std::vector<std::uint8_t> hidden_;
};

}  // namespace adit::render
