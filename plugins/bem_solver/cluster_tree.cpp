#include "cluster_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace adit::bem {

void Box::add(Vec3 p) {
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
}

void Box::add(const Box& b) {
  add(b.lo);
  add(b.hi);
}

double Box::diameter() const { return norm(hi - lo); }

double Box::distance(const Box& b) const {
  auto gap = [](double lo1, double hi1, double lo2, double hi2) { return std::max({0.0, lo2 - hi1, lo1 - hi2}); };
  const Vec3 g{gap(lo.x, hi.x, b.lo.x, b.hi.x), gap(lo.y, hi.y, b.lo.y, b.hi.y), gap(lo.z, hi.z, b.lo.z, b.hi.z)};
  return norm(g);
}

ClusterTree build_cluster_tree(const std::vector<Vec3>& positions, const std::vector<Box>& supports,
                               std::size_t leaf_size) {
  ClusterTree tree;
  const std::uint32_t n = static_cast<std::uint32_t>(positions.size());
  tree.order.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) tree.order[k] = k;
  tree.clusters.reserve(4 * n / std::max<std::size_t>(1, leaf_size) + 2);
  std::function<int(std::uint32_t, std::uint32_t)> build = [&](std::uint32_t begin, std::uint32_t end) {
    const int id = static_cast<int>(tree.clusters.size());
    tree.clusters.emplace_back();
    Cluster c;
    c.begin = begin;
    c.end = end;
    for (std::uint32_t k = begin; k < end; ++k) {
      c.box.add(positions[tree.order[k]]);
      c.support.add(supports[tree.order[k]]);
    }
    if (end - begin > leaf_size) {
      const Vec3 extent = c.box.hi - c.box.lo;
      const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      auto coord = [&](std::uint32_t e) { return component(positions[e], axis); };
      const double mid = 0.5 * (component(c.box.lo, axis) + component(c.box.hi, axis));
      auto first = tree.order.begin() + begin, last = tree.order.begin() + end;
      auto split = std::stable_partition(first, last, [&](std::uint32_t e) { return coord(e) < mid; });
      if (split == first || split == last) {  // all on one side of the midpoint: split at the median
        split = first + (end - begin) / 2;
        std::nth_element(first, split, last, [&](std::uint32_t a, std::uint32_t b) {
          return coord(a) < coord(b) || (coord(a) == coord(b) && a < b);
        });
      }
      const std::uint32_t cut = static_cast<std::uint32_t>(split - tree.order.begin());
      c.child[0] = build(begin, cut);
      c.child[1] = build(cut, end);
    }
    tree.clusters[id] = c;
    return id;
  };
  if (n > 0) build(0, n);
  tree.position.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) tree.position[tree.order[k]] = k;
  for (std::size_t id = 0; id < tree.clusters.size(); ++id)
    if (tree.clusters[id].leaf()) tree.leaves.push_back(static_cast<int>(id));
  std::sort(tree.leaves.begin(), tree.leaves.end(),
            [&](int a, int b) { return tree.clusters[a].begin < tree.clusters[b].begin; });
  return tree;
}

std::vector<BlockLeaf> build_block_leaves(const ClusterTree& rows, const ClusterTree& cols, double eta) {
  return build_block_leaves(rows, cols, [eta](const Cluster& a, const Cluster& b) {
    const double dist = a.box.distance(b.support);
    return dist > 0 && std::min(a.box.diameter(), b.support.diameter()) <= eta * dist;
  });
}

std::vector<BlockLeaf> build_block_leaves(const ClusterTree& rows, const ClusterTree& cols,
                                          const std::function<bool(const Cluster&, const Cluster&)>& admissible) {
  std::vector<BlockLeaf> leaves;
  if (rows.clusters.empty() || cols.clusters.empty()) return leaves;
  std::function<void(int, int)> visit = [&](int r, int c) {
    const Cluster& a = rows.clusters[r];
    const Cluster& b = cols.clusters[c];
    if (admissible(a, b)) {
      leaves.push_back({r, c, true});
      return;
    }
    if (a.leaf() && b.leaf()) {
      leaves.push_back({r, c, false});
    } else if (a.leaf()) {
      for (int j : b.child) visit(r, j);
    } else if (b.leaf()) {
      for (int i : a.child) visit(i, c);
    } else {
      for (int i : a.child)
        for (int j : b.child) visit(i, j);
    }
  };
  visit(0, 0);
  return leaves;
}

}  // namespace adit::bem
