// Cluster trees for the hierarchical matrix: entities (nodes or elements)
// split by bisecting their bounding box along its longest side, and the
// block tree of a pair of cluster trees, whose leaves are either admissible
// (far apart: low rank) or small enough to store dense.
#pragma once

#include "vector_math.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace adit::bem {

struct Box {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};

  void add(Vec3 p);
  void add(const Box& b);
  double diameter() const;
  double distance(const Box& b) const;  // 0 when they overlap
};

struct Cluster {
  std::uint32_t begin = 0, end = 0;  // range in ClusterTree::order
  int child[2] = {-1, -1};
  Box box;      // of the entities' positions (collocation points, centroids)
  Box support;  // of everything the entities' integrals touch
  std::size_t size() const { return end - begin; }
  bool leaf() const { return child[0] < 0; }
};

struct ClusterTree {
  std::vector<Cluster> clusters;        // clusters[0] is the root
  std::vector<std::uint32_t> order;     // entity at each tree position
  std::vector<std::uint32_t> position;  // tree position of each entity
  std::vector<int> leaves;              // leaf clusters, in tree order
};

// positions[k] and supports[k] describe entity k. Leaves hold at most leaf_size entities.
ClusterTree build_cluster_tree(const std::vector<Vec3>& positions, const std::vector<Box>& supports,
                               std::size_t leaf_size);

struct BlockLeaf {
  int row = 0, col = 0;  // clusters of the row and column trees
  bool admissible = false;
};

// Admissible: min(diam) <= eta * dist, with the row positions' box against
// the column supports' box.
std::vector<BlockLeaf> build_block_leaves(const ClusterTree& rows, const ClusterTree& cols, double eta);

// The same with any admissibility condition (row cluster, column cluster).
std::vector<BlockLeaf> build_block_leaves(const ClusterTree& rows, const ClusterTree& cols,
                                          const std::function<bool(const Cluster&, const Cluster&)>& admissible);

}  // namespace adit::bem
