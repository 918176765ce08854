#include "node_insertion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <unordered_map>

namespace adit::facer {

namespace {

constexpr int kMaxLevel = 16;
constexpr double kBoundaryClearance = 0.6;  // in box sizes (quadtree)
constexpr double kSegmentClearance = 0.55;  // in lengths of the nearest boundary segment

void bounds(const std::vector<Loop2>& loops, Point2& lo, Point2& hi) {
  lo = {INFINITY, INFINITY};
  hi = {-INFINITY, -INFINITY};
  for (const Loop2& l : loops) {
    for (const Point2& p : l.points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  }
}

struct Builder {
  const Quadtree& tree;
  const std::vector<Point2>& boundary;
  double element_size;
  int min_box_level;  // deepest level allowed
  std::set<QuadBox> leaves;

  bool holds(const QuadBox& b, Point2 p) const {
    const double s = tree.box_size(b.level);
    const double x0 = tree.corner.x + b.i * s, y0 = tree.corner.y + b.j * s;
    return p.x >= x0 && p.x < x0 + s && p.y >= y0 && p.y < y0 + s;
  }

  void split(const QuadBox& b, const std::vector<std::size_t>& inside) {
    const bool too_big = tree.box_size(b.level) > element_size;
    if (b.level >= min_box_level || (!too_big && inside.size() <= 1)) {
      leaves.insert(b);
      return;
    }
    for (int c = 0; c < 4; ++c) {
      const QuadBox child{b.level + 1, 2 * b.i + (c & 1), 2 * b.j + (c >> 1)};
      std::vector<std::size_t> sub;
      for (std::size_t k : inside) {
        if (holds(child, boundary[k])) sub.push_back(k);
      }
      split(child, sub);
    }
  }

  // The leaf covering box b's area, if one at b's level or coarser exists.
  const QuadBox* covering_leaf(QuadBox b) const {
    for (int up = 0; up <= b.level; ++up) {
      const QuadBox a{b.level - up, b.i >> up, b.j >> up};
      auto it = leaves.find(a);
      if (it != leaves.end()) return &*it;
    }
    return nullptr;
  }

  void balance() {
    for (bool changed = true; changed;) {
      changed = false;
      const std::vector<QuadBox> current(leaves.begin(), leaves.end());
      for (const QuadBox& b : current) {
        if (!leaves.count(b) || b.level < 2) continue;
        const long long n = 1LL << b.level;
        for (int di = -1; di <= 1 && leaves.count(b); ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            if ((di == 0 && dj == 0) || b.i + di < 0 || b.j + dj < 0 || b.i + di >= n || b.j + dj >= n) continue;
            const QuadBox* coarse = covering_leaf({b.level, b.i + di, b.j + dj});
            if (coarse && coarse->level < b.level - 1) {
              const QuadBox parent = *coarse;
              leaves.erase(parent);
              for (int c = 0; c < 4; ++c) leaves.insert({parent.level + 1, 2 * parent.i + (c & 1), 2 * parent.j + (c >> 1)});
              changed = true;
            }
          }
        }
      }
    }
  }
};

}  // namespace

Quadtree balanced_quadtree(const std::vector<Loop2>& loops, double element_size) {
  Quadtree tree;
  Point2 lo, hi;
  bounds(loops, lo, hi);
  const double side = std::max(hi.x - lo.x, hi.y - lo.y);
  // Root side element_size * 2^k, so the largest leaves match the element
  // size; a margin keeps boundary nodes on the bounding box inside.
  tree.size = element_size;
  while (tree.size < side * 1.02 + 1e-9 && tree.size < element_size * (1LL << kMaxLevel)) tree.size *= 2;
  tree.corner = {(lo.x + hi.x) / 2 - tree.size / 2, (lo.y + hi.y) / 2 - tree.size / 2};
  // Boundary nodes shared by two loops count once.
  std::vector<Point2> boundary;
  for (const Loop2& l : loops) boundary.insert(boundary.end(), l.points.begin(), l.points.end());
  std::sort(boundary.begin(), boundary.end(),
            [](Point2 a, Point2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  const double same = 1e-9 * std::max(side, element_size);
  boundary.erase(std::unique(boundary.begin(), boundary.end(),
                             [same](Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y) <= same; }),
                 boundary.end());
  // Never finer than element_size / 16: nearly coincident boundary nodes
  // (at a crossing of two loops) must not drive the tree to the bottom.
  int deepest = 0;
  while (deepest < kMaxLevel && tree.box_size(deepest) > element_size / 16) ++deepest;
  Builder builder{tree, boundary, element_size, deepest, {}};
  std::vector<std::size_t> all(boundary.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  builder.split({0, 0, 0}, all);
  builder.balance();
  tree.leaves.assign(builder.leaves.begin(), builder.leaves.end());
  return tree;
}

std::vector<Point2> quadtree_nodes(const std::vector<Loop2>& loops, double element_size) {
  const Quadtree tree = balanced_quadtree(loops, element_size);
  int deepest = 0;
  for (const QuadBox& b : tree.leaves) deepest = std::max(deepest, b.level);
  // Corner in units of the deepest level -> smallest size of a box there.
  std::map<std::pair<long long, long long>, double> corners;
  for (const QuadBox& b : tree.leaves) {
    const long long scale = 1LL << (deepest - b.level);
    const double s = tree.box_size(b.level);
    for (int c = 0; c < 4; ++c) {
      const std::pair<long long, long long> key{(b.i + (c & 1)) * scale, (b.j + (c >> 1)) * scale};
      auto it = corners.find(key);
      if (it == corners.end() || it->second > s) corners[key] = s;
    }
  }
  std::vector<Point2> nodes;
  const double unit = tree.box_size(deepest);
  for (const auto& [key, s] : corners) {
    const Point2 p{tree.corner.x + key.first * unit, tree.corner.y + key.second * unit};
    if (region_code(loops, p) == 0) continue;
    // Clear of the boundary by a share of the box and of the nearest
    // boundary segment, so the triangle on that segment is not flat.
    double segment = 0;
    const double d = distance_to_boundary(loops, p, &segment);
    if (d < kBoundaryClearance * s || d < kSegmentClearance * segment) continue;
    nodes.push_back(p);
  }
  return nodes;
}

std::vector<Point2> grid_nodes(const std::vector<Loop2>& loops, double element_size, double min_distance,
                               std::uint32_t seed) {
  Point2 lo, hi;
  bounds(loops, lo, hi);
  const double r = element_size, keep_apart = min_distance * element_size;
  const long long nx = std::max(1LL, static_cast<long long>(std::ceil((hi.x - lo.x) / r)));
  const long long ny = std::max(1LL, static_cast<long long>(std::ceil((hi.y - lo.y) / r)));
  // Hash of accepted and boundary nodes by cell of size keep_apart.
  const double cell = std::max(keep_apart, 1e-12);
  std::unordered_map<long long, std::vector<Point2>> hash;
  auto key = [&](long long cx, long long cy) { return cx * 73856093LL ^ cy * 19349663LL; };
  auto add = [&](Point2 p) {
    hash[key(static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell)))].push_back(p);
  };
  auto too_close = [&](Point2 p) {
    const long long cx = static_cast<long long>(std::floor(p.x / cell)), cy = static_cast<long long>(std::floor(p.y / cell));
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = hash.find(key(cx + dx, cy + dy));
        if (it == hash.end()) continue;
        for (const Point2& q : it->second) {
          if (std::hypot(p.x - q.x, p.y - q.y) < keep_apart) return true;
        }
      }
    }
    return false;
  };
  for (const Loop2& l : loops) for (const Point2& p : l.points) add(p);
  // mt19937's output sequence is fixed by the standard; the conversion to
  // [0, 1) is done here so results do not depend on the library.
  std::mt19937 rng(seed);
  auto uniform = [&rng]() { return static_cast<double>(rng()) / 4294967296.0; };
  std::vector<Point2> nodes;
  for (long long j = 0; j < ny; ++j) {
    for (long long i = 0; i < nx; ++i) {
      for (int attempt = 0; attempt < 5; ++attempt) {
        const Point2 p{lo.x + (i + uniform()) * r, lo.y + (j + uniform()) * r};
        if (region_code(loops, p) == 0 || too_close(p)) continue;
        double segment = 0;
        const double d = distance_to_boundary(loops, p, &segment);
        if (d < kBoundaryClearance * r || d < kSegmentClearance * segment) continue;
        nodes.push_back(p);
        add(p);
        break;
      }
    }
  }
  return nodes;
}

}  // namespace adit::facer
