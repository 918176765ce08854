#include "plane_section.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace adit::cutting_plane {
namespace {

// A polygon corner during clipping: position, rock fraction, box slack.
struct Corner {
  Vec3 p;
  double rock;
  unsigned outside = 0;  // lattice corners: bit f set when outside box face f (the clip order)
  double value = 0;      // lattice corners wholly in rock: the interpolated value
};

constexpr int kMaxCorners = 16;  // a square clipped by 6 box planes and the rock

struct Polygon {
  Corner c[kMaxCorners];
  int size = 0;
};

// Keeps the part where f >= 0, f linear along edges.
template <class F>
Polygon clip(const Polygon& in, F&& f) {
  Polygon out;
  for (int n = 0; n < in.size; ++n) {
    const Corner& a = in.c[n];
    const Corner& b = in.c[(n + 1) % in.size];
    const double fa = f(a), fb = f(b);
    if (fa >= 0) out.c[out.size++] = a;
    if ((fa >= 0) != (fb >= 0) && out.size < kMaxCorners) {
      const double t = fa / (fa - fb);
      out.c[out.size++] = {a.p + t * (b.p - a.p), a.rock + t * (b.rock - a.rock)};
    }
  }
  return out;
}

}  // namespace

void plane_axes(Vec3 n, Vec3& u, Vec3& v) {
  if (std::abs(n.z) > 0.999999) {
    u = {1, 0, 0};
  } else {
    // Horizontal first axis: for vertical planes it runs along the strike.
    const Vec3 horizontal = cross(Vec3{0, 0, 1}, n);
    u = (1.0 / std::sqrt(dot(horizontal, horizontal))) * horizontal;
  }
  v = cross(n, u);
}

void cut(const viz::GridSampler& sampler, const viz::ScalarSource& source, const Plane& plane, double step,
         Section& s, std::size_t max_cells) {
  s.positions.clear();
  s.values.clear();
  s.triangles.clear();
  const Grid3D& g = sampler.grid();
  const Vec3 lo = g.origin;
  const Vec3 hi = g.point(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1);
  Vec3 u, v;
  plane_axes(plane.normal, u, v);
  const Vec3 centre = plane.position * plane.normal;

  // In-plane extent: the box corners projected onto u and v.
  double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
  double dmin = INFINITY, dmax = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z};
    umin = std::min(umin, dot(p, u));
    umax = std::max(umax, dot(p, u));
    vmin = std::min(vmin, dot(p, v));
    vmax = std::max(vmax, dot(p, v));
    dmin = std::min(dmin, dot(p, plane.normal));
    dmax = std::max(dmax, dot(p, plane.normal));
  }
  const double slack = 1e-9 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1.0});
  if (plane.position < dmin - slack || plane.position > dmax + slack) return;
  if (!(step > 0)) throw Error("cutting plane: the sampling step must be positive");
  const int nu = std::max(1, static_cast<int>(std::ceil((umax - umin) / step - 1e-9)));
  const int nv = std::max(1, static_cast<int>(std::ceil((vmax - vmin) / step - 1e-9)));
  if (static_cast<double>(nu) * nv > static_cast<double>(max_cells))
    throw Error("cutting plane: sampling step " + std::to_string(step) + " gives " +
                std::to_string(static_cast<double>(nu) * nv) + " cells, more than " + std::to_string(max_cells));
  const double du = (umax - umin) / nu, dv = (vmax - vmin) / nv;
  const Vec3 base = centre - dot(centre, u) * u - dot(centre, v) * v;  // the plane point with u = v = 0
  auto lattice_point = [&](int a, int b) { return base + (umin + a * du) * u + (vmin + b * dv) * v; };

  auto box_distance = [&](const Vec3& p) {
    return std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z}) + slack;
  };
  auto rock_at = [&](const Vec3& p) {
    viz::GridSampler::Cell cell;
    return sampler.locate(p, cell) ? sampler.rock_fraction(cell) : 1.0;
  };
  auto value_at = [&](const Vec3& p) {
    viz::GridSampler::Cell cell;
    return sampler.locate(p, cell) ? sampler.interpolate(cell, source) : std::nan("");
  };
  // Lattice corners: position, rock fraction and value, computed once; scratch
  // kept between calls so a sweep does not fault in fresh pages each time.
  thread_local std::vector<Corner> corners;
  thread_local std::vector<std::uint32_t> shared;
  corners.resize(static_cast<std::size_t>(nu + 1) * (nv + 1));
  for (int b = 0; b <= nv; ++b)
    for (int a = 0; a <= nu; ++a) {
      const Vec3 p = lattice_point(a, b);
      const double to_face[6] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z};
      unsigned outside = 0;
      for (int face = 0; face < 6; ++face) outside |= (to_face[face] < 0 ? 1u : 0u) << face;
      if (box_distance(p) < slack) outside |= 1u << 6;  // bit 6: not strictly inside
      // Located once for both: the rock fraction and, where it is all rock
      // (the corner may become a shared vertex), the value.
      viz::GridSampler::Cell cell;
      double rock = 1.0, x = std::nan("");
      if (sampler.locate(p, cell)) {
        rock = sampler.rock_fraction(cell);
        if (rock >= 1.0) x = sampler.interpolate(cell, source);
      }
      corners[a + (nu + 1) * static_cast<std::size_t>(b)] = {p, rock, outside, x};
    }

  // Interior all-rock cells (the common case) share lattice vertices.
  constexpr std::uint32_t kNone = 0xffffffffu;
  shared.assign(corners.size(), kNone);
  auto add_vertex = [&](const Vec3& p, double x) {
    s.positions.push_back(p);
    s.values.push_back(x);
    return static_cast<std::uint32_t>(s.positions.size() - 1);
  };
  s.positions.reserve(corners.size());
  s.values.reserve(corners.size());
  s.triangles.reserve(6 * static_cast<std::size_t>(nu) * nv);
  for (int b = 0; b < nv; ++b) {
    for (int a = 0; a < nu; ++a) {
      const std::size_t at = a + (nu + 1) * static_cast<std::size_t>(b);
      const std::size_t quad[4] = {at, at + 1, at + nu + 2, at + nu + 1};
      // All four corners beyond one face: clipping to it leaves nothing.
      if (corners[quad[0]].outside & corners[quad[1]].outside & corners[quad[2]].outside &
          corners[quad[3]].outside & 63u)
        continue;
      bool inside_box = true, all_rock = true;
      for (std::size_t q : quad) {
        inside_box &= (corners[q].outside & (1u << 6)) == 0;
        all_rock &= corners[q].rock >= 1.0;
      }
      if (inside_box && all_rock) {
        std::uint32_t id[4];
        for (int n = 0; n < 4; ++n) {
          if (shared[quad[n]] == kNone) shared[quad[n]] = add_vertex(corners[quad[n]].p, corners[quad[n]].value);
          id[n] = shared[quad[n]];
        }
        s.triangles.insert(s.triangles.end(), {id[0], id[1], id[2], id[0], id[2], id[3]});
        continue;
      }
      Polygon poly;
      poly.size = 4;
      for (int n = 0; n < 4; ++n) poly.c[n] = corners[quad[n]];
      if (!inside_box) {
        // Clip to each face of the box in turn, then recompute the rock
        // fraction at the new corners.
        const double bounds[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
        for (int face = 0; face < 6 && poly.size >= 3; ++face) {
          const int axis = face / 2;
          const double sign = face % 2 == 0 ? 1.0 : -1.0;
          poly = clip(poly, [&](const Corner& c) {
            const double x = axis == 0 ? c.p.x : axis == 1 ? c.p.y : c.p.z;
            return sign * (x - bounds[face]);
          });
        }
        for (int n = 0; n < poly.size; ++n) poly.c[n].rock = rock_at(poly.c[n].p);
      }
      if (poly.size < 3) continue;
      poly = clip(poly, [](const Corner& c) { return c.rock - 0.5; });
      if (poly.size < 3) continue;
      const std::uint32_t first = add_vertex(poly.c[0].p, value_at(poly.c[0].p));
      for (int n = 1; n < poly.size; ++n) add_vertex(poly.c[n].p, value_at(poly.c[n].p));
      for (int n = 1; n + 1 < poly.size; ++n)
        s.triangles.insert(s.triangles.end(), {first, first + n, first + n + 1});
    }
  }
}

}  // namespace adit::cutting_plane
