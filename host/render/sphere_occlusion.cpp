#include "render/sphere_occlusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::render {
namespace {

// How far the test stays on the safe side of what the rasteriser does.
constexpr float kPixelMargin = 0.1f;    // pixels
constexpr float kRadiusMargin = 0.05f;  // pixels, from the point/sprite boundary
constexpr float kDepthMargin = 1e-5f;   // normalised device depth (-1..1)
// The order points are tested in: by tiles of the screen (a tile's part
// of the buffer stays in the cache), nearest first within each, by
// buckets of depth (within one, any order: the buffer keeps the nearest
// cover of each pixel whatever the order, only fewer points are found
// hidden). Points near a tile's edge reach into the next: still sound.
constexpr int kTile = 64;      // pixels
constexpr int kBuckets = 256;  // of depth, in each tile

// std::ceil and std::floor to int, without a library call (no SSE4.1 in
// the baseline instruction set).
int ceil_int(float v) {
  const int i = int(v);
  return i < v ? i + 1 : i;
}
int floor_int(float v) {
  const int i = int(v);
  return i > v ? i - 1 : i;
}

// sphere_on_screen with the matrices' entries at hand (it runs for every
// sphere of every frame).
struct Projector {
  explicit Projector(const glm::mat4& p, glm::vec2 viewport)
      : orthographic(p[3][3] == 1.0f), p(p), viewport(viewport) {}
  bool orthographic;
  glm::mat4 p;
  glm::vec2 viewport;

  // The tangent slopes' middle and half spread from the eye to the circle
  // (centre a across, d ahead, radius r): kSphereVertex's tangents().
  static void tangents(float a, float d, float r, float& middle, float& half) {
    const float k = r * std::sqrt(std::max(a * a + d * d - r * r, 0.0f));
    const float e = d * d - r * r;
    middle = a * d / e;
    half = k / e;
  }

  SphereOnScreen operator()(glm::vec3 c, float r) const {
    SphereOnScreen s;
    float mx, my, hx, hy, front_z, front_w;
    if (orthographic) {
      mx = p[0][0] * c.x + p[3][0];
      my = p[1][1] * c.y + p[3][1];
      hx = r * p[0][0];
      hy = r * p[1][1];
      front_z = c.z + r;
      front_w = 1.0f;
    } else {
      const float d = -c.z;
      if (d <= r * 1.001f) return s;  // the eye inside or level with it: not drawn
      tangents(c.x, d, r, mx, hx);
      tangents(c.y, d, r, my, hy);
      mx *= p[0][0];
      hx *= p[0][0];
      my *= p[1][1];
      hy *= p[1][1];
      front_z = c.z * (1.0f - r / std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z));
      front_w = -front_z;
    }
    s.radius = 0.5f * std::max(hx * viewport.x, hy * viewport.y);
    s.centre = {(0.5f * mx + 0.5f) * viewport.x, (0.5f * my + 0.5f) * viewport.y};
    s.depth = -front_z;
    const float clip_z = p[2][2] * front_z + p[3][2];
    s.ndc_depth = std::clamp(clip_z / front_w, -1.0f, 1.0f);
    return s;
  }
};

}  // namespace

SphereOnScreen sphere_on_screen(glm::vec3 c, float r, const glm::mat4& projection,
                                glm::vec2 viewport) {
  return Projector(projection, viewport)(c, r);
}

std::size_t SphereOcclusion::select(const std::vector<float>& spheres, const SphereFrame& frame,
                                    std::vector<float>& shown, std::vector<float>& large) {
  const std::size_t n = spheres.size() / 5;
  const Projector project(frame.projection, frame.viewport);
  const glm::mat4& v = frame.view;
  large.clear();
  shown.clear();
  // Plain points with their centre on the screen and their depth inside
  // the clip range take part; everything else is drawn as it is.
  sorted_.clear();
  float near = std::numeric_limits<float>::infinity(), far = -near;
  glm::vec2 lo(near), hi(far);  // the candidates' centres
  for (std::size_t i = 0; i < n; ++i) {
    const float* s = &spheres[5 * i];
    const glm::vec3 c(v[0][0] * s[0] + v[1][0] * s[1] + v[2][0] * s[2] + v[3][0],
                      v[0][1] * s[0] + v[1][1] * s[1] + v[2][1] * s[2] + v[3][1],
                      v[0][2] * s[0] + v[1][2] * s[1] + v[2][2] * s[2] + v[3][2]);
    const SphereOnScreen on = project(c, s[3]);
    // With a margin: the vertex shader has the last word.
    if (on.radius >= 0.9f * frame.large_radius) large.insert(large.end(), s, s + 5);
    if (!frame.occlude || !(on.radius > 0.0f) || on.radius >= frame.point_radius - kRadiusMargin)
      continue;
    if (!(on.centre.x >= 0.0f && on.centre.x < frame.viewport.x && on.centre.y >= 0.0f &&
          on.centre.y < frame.viewport.y))
      continue;
    if (!(std::abs(on.ndc_depth) < 1.0f - kDepthMargin)) continue;
    sorted_.push_back({on, std::uint32_t(i)});
    near = std::min(near, on.ndc_depth);
    far = std::max(far, on.ndc_depth);
    lo = glm::min(lo, on.centre);
    hi = glm::max(hi, on.centre);
  }
  if (!frame.occlude) return 0;
  std::size_t dropped = 0;
  hidden_.assign(n, 0);
  if (!sorted_.empty()) {
    // Sorted by tile, then depth bucket (a counting sort), the records
    // themselves moved so that they are read in sequence.
    const int tiles_x = int(frame.viewport.x) / kTile + 1,
              tiles_y = int(frame.viewport.y) / kTile + 1;
    const int keys = tiles_x * tiles_y * kBuckets;
    const float scale = far > near ? (kBuckets - 1) / (far - near) : 0.0f;
    auto key = [&](const Candidate& c) {
      const int tile = int(c.on.centre.y) / kTile * tiles_x + int(c.on.centre.x) / kTile;
      return tile * kBuckets + int((c.on.ndc_depth - near) * scale);
    };
    bucket_start_.assign(std::size_t(keys) + 1, 0);
    for (const Candidate& c : sorted_) ++bucket_start_[key(c) + 1];
    for (int k = 0; k < keys; ++k) bucket_start_[k + 1] += bucket_start_[k];
    order_.resize(sorted_.size());
    for (const Candidate& c : sorted_) order_[bucket_start_[key(c)]++] = c;
    // The buffer spans the candidates' pixels only (often a part of the
    // picture): less to clear, and more of it stays in the cache.
    const int reach_most = ceil_int((frame.point_radius + kPixelMargin)) + 1;
    const int left = std::max(0, int(lo.x) - reach_most);
    const int bottom = std::max(0, int(lo.y) - reach_most);
    const int right = std::min(int(frame.viewport.x) - 1, int(hi.x) + reach_most);
    const int top = std::min(int(frame.viewport.y) - 1, int(hi.y) + reach_most);
    const int row_length = right - left + 1;
    depth_.assign(std::size_t(row_length) * std::size_t(top - bottom + 1),
                  std::numeric_limits<float>::infinity());
    // Pixel centres (x + 0.5, y + 0.5) of rows [y0, y1] within `radius` of
    // `centre`, each row's run handed to `visit(row, first, last)`;
    // stops when visit returns false.
    auto runs = [&](glm::vec2 centre, float radius, auto&& visit) {
      const int y0 = std::max(bottom, ceil_int((centre.y - radius - 0.5f)));
      const int y1 = std::min(top, floor_int((centre.y + radius - 0.5f)));
      for (int y = y0; y <= y1; ++y) {
        const float dy = y + 0.5f - centre.y;
        const float span = radius * radius - dy * dy;
        if (span < 0.0f) continue;
        const float half = std::sqrt(span);
        const int x0 = std::max(left, ceil_int((centre.x - half - 0.5f)));
        const int x1 = std::min(right, floor_int((centre.x + half - 0.5f)));
        float* row = depth_.data() + std::size_t(y - bottom) * std::size_t(row_length);
        if (x0 <= x1 && !visit(row, x0 - left, x1 - left)) return;
      }
    };
    for (const Candidate& next : order_) {
      const SphereOnScreen& on = next.on;
      // The point's disc: gl_PointSize max(2 r, 1), pixels whose centre is
      // within half of it (the fragment shader discards the corners).
      const float disc = std::max(on.radius, 0.5f);
      const float behind = on.ndc_depth - kDepthMargin;
      bool hidden = true;
      runs(on.centre, disc + kPixelMargin, [&](const float* row, int first, int last) {
        for (int x = first; x <= last; ++x)
          if (!(row[x] < behind)) return hidden = false;
        return true;
      });
      if (hidden) {
        hidden_[next.index] = 1;
        ++dropped;
        continue;
      }
      // What it certainly covers: the disc less the margin.
      const float sure = disc - kPixelMargin;
      if (sure <= 0.0f) continue;
      const float depth = on.ndc_depth;
      runs(on.centre, sure, [&](float* row, int first, int last) {
        for (int x = first; x <= last; ++x) row[x] = std::min(row[x], depth);
        return true;
      });
    }
  }
  shown.reserve(5 * (n - dropped));
  for (std::size_t i = 0; i < n; ++i)
    if (!hidden_[i]) shown.insert(shown.end(), &spheres[5 * i], &spheres[5 * i] + 5);
  return dropped;
}

}  // namespace adit::render
