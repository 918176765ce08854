#include "far_pairs.h"

#include <algorithm>

namespace adit::bem {

FarMode cheapest(double targets, double elements, double nodes) {
  const double direct = targets * elements, sources = targets * nodes, at_nodes = nodes * elements,
               both = nodes * nodes;
  const double best = std::min({direct, sources, at_nodes, both});
  if (direct == best) return FarMode::Direct;
  if (sources == best) return FarMode::Sources;
  if (at_nodes == best) return FarMode::Targets;
  return FarMode::Both;
}

std::vector<int> parents_of(const ClusterTree& tree) {
  std::vector<int> parent(tree.clusters.size(), -1);
  for (std::size_t c = 0; c < tree.clusters.size(); ++c)
    for (int child : tree.clusters[c].child)
      if (child >= 0) parent[child] = static_cast<int>(c);
  return parent;
}

std::vector<double> largest_elements(const BoundaryMesh& mesh, const ClusterTree& elements) {
  std::vector<double> largest(elements.clusters.size(), 0);
  for (std::size_t c = 0; c < elements.clusters.size(); ++c)
    for (std::uint32_t q = elements.clusters[c].begin; q < elements.clusters[c].end; ++q)
      largest[c] = std::max(largest[c], mesh.elements[elements.order[q]].size);
  return largest;
}

FarPairPlan plan_far_pairs(const ClusterTree& targets, const ClusterTree& elements,
                           const std::function<bool(const Cluster&, const Cluster&)>& admissible,
                           int chebyshev_nodes) {
  std::vector<BlockLeaf> leaves;
  std::function<void(int, int)> visit = [&](int r, int c) {
    const Cluster& a = targets.clusters[r];
    const Cluster& b = elements.clusters[c];
    if (admissible(a, b)) return leaves.push_back({r, c, true});
    if (a.leaf() && b.leaf()) return leaves.push_back({r, c, false});
    if (b.leaf() || (!a.leaf() && a.box.diameter() >= b.support.diameter())) {
      for (int i : a.child) visit(i, c);
    } else {
      for (int j : b.child) visit(r, j);
    }
  };
  if (!targets.order.empty() && !elements.order.empty()) visit(0, 0);

  FarPairPlan plan;
  plan.near_of.resize(targets.clusters.size());
  plan.far_of.resize(targets.clusters.size());
  plan.needs_sources.assign(elements.clusters.size(), 0);
  plan.has_local.assign(targets.clusters.size(), 0);
  for (const BlockLeaf& l : leaves) {
    if (!l.admissible) {
      plan.near_of[l.row].push_back(l.col);
      continue;
    }
    const FarMode mode = cheapest(double(targets.clusters[l.row].size()),
                                  double(elements.clusters[l.col].size()), double(chebyshev_nodes));
    plan.far_of[l.row].push_back({l.col, mode});
    if (mode == FarMode::Sources || mode == FarMode::Both) plan.needs_sources[l.col] = 1;
    if (mode == FarMode::Targets || mode == FarMode::Both) plan.has_local[l.row] = 1;
  }
  return plan;
}

}  // namespace adit::bem
