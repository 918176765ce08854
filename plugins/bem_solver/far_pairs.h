// The plan both fast sums share (grid and probe fields, fast_field; the
// right-hand side, fast_loads): pairs of a target cluster B and an element
// cluster C found by a dual traversal of their trees, near pairs summed
// exactly, far pairs by whichever of four Chebyshev schemes costs least.
#pragma once

#include "boundary_mesh.h"
#include "cluster_tree.h"

#include <functional>
#include <vector>

namespace adit::bem {

// How a far pair (target cluster B, element cluster C) is summed.
enum class FarMode : unsigned char {
  Direct,   // every element at every point (one-point rule)
  Sources,  // C's Chebyshev sources at every point of B
  Targets,  // every element at B's Chebyshev nodes, interpolated
  Both,     // C's Chebyshev sources at B's Chebyshev nodes
};

struct FarPair {
  int cluster = 0;  // of the element tree
  FarMode mode = FarMode::Direct;
};

// The cheapest mode for `targets` points, `elements` elements and
// `nodes` Chebyshev nodes a box.
FarMode cheapest(double targets, double elements, double nodes);

// Each cluster's parent (-1 for the root).
std::vector<int> parents_of(const ClusterTree& tree);

// The largest element of each cluster of the element tree.
std::vector<double> largest_elements(const BoundaryMesh& mesh, const ClusterTree& elements);

struct FarPairPlan {
  std::vector<std::vector<int>> near_of;     // by target cluster: element clusters
  std::vector<std::vector<FarPair>> far_of;  // by target cluster
  std::vector<char> needs_sources;           // by element cluster
  std::vector<char> has_local;               // by target cluster
};

// Pairs of about equal size: the larger of the two clusters is split until
// a pair is admissible or both are leaves.
FarPairPlan plan_far_pairs(const ClusterTree& targets, const ClusterTree& elements,
                           const std::function<bool(const Cluster&, const Cluster&)>& admissible,
                           int chebyshev_nodes);

}  // namespace adit::bem
