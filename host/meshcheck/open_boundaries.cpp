// Open edges chained into boundaries: components of the graph the open
// edges make on the nodes, each walked as a loop when it is one.
#include "mesh_check_parts.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace adit::core::meshcheck {

namespace {

// Orders a simple loop's edges by walking it from its lowest node towards
// the lower of that node's two neighbours (deterministic for a given mesh).
void walk_loop(OpenBoundary& b, const std::map<std::uint32_t, std::vector<std::size_t>>& at) {
  std::vector<MeshEdge> walked;
  std::vector<std::uint32_t> nodes;
  const std::uint32_t start = at.begin()->first;
  auto other = [&](std::size_t e, std::uint32_t node) {
    return b.edges[e].a == node ? b.edges[e].b : b.edges[e].a;
  };
  const std::vector<std::size_t>& first = at.at(start);
  std::size_t edge = other(first[0], start) < other(first[1], start) ? first[0] : first[1];
  std::uint32_t node = start;
  do {
    nodes.push_back(node);
    walked.push_back(b.edges[edge]);
    node = other(edge, node);
    const std::vector<std::size_t>& here = at.at(node);
    edge = here[0] == edge ? here[1] : here[0];
  } while (node != start);
  b.edges = std::move(walked);
  b.nodes = std::move(nodes);
}

}  // namespace

std::vector<OpenBoundary> chain_open_edges(std::uint32_t surface,
                                           const std::vector<MeshEdge>& open) {
  // Components by union-find over the nodes the open edges use.
  std::vector<std::uint32_t> node_ids;
  for (const MeshEdge& e : open) node_ids.insert(node_ids.end(), {e.a, e.b});
  std::sort(node_ids.begin(), node_ids.end());
  node_ids.erase(std::unique(node_ids.begin(), node_ids.end()), node_ids.end());
  auto index = [&](std::uint32_t node) {
    return std::size_t(std::lower_bound(node_ids.begin(), node_ids.end(), node) - node_ids.begin());
  };
  std::vector<std::size_t> parent(node_ids.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const MeshEdge& e : open) {
    const std::size_t x = find(index(e.a)), y = find(index(e.b));
    if (x != y) parent[std::max(x, y)] = std::min(x, y);  // the root is the lowest node
  }
  std::map<std::size_t, OpenBoundary> by_root;  // ordered by lowest node
  for (const MeshEdge& e : open) {
    OpenBoundary& b = by_root[find(index(e.a))];
    b.surface = surface;
    b.edges.push_back(e);
  }
  std::vector<OpenBoundary> boundaries;
  for (auto& [root, b] : by_root) {
    std::map<std::uint32_t, std::vector<std::size_t>> at;  // node -> its open edges
    for (std::size_t i = 0; i < b.edges.size(); ++i) {
      at[b.edges[i].a].push_back(i);
      at[b.edges[i].b].push_back(i);
    }
    b.loop = b.edges.size() >= 3 &&
             std::all_of(at.begin(), at.end(), [](const auto& n) { return n.second.size() == 2; });
    if (b.loop) {
      walk_loop(b, at);
    } else {
      for (const auto& entry : at) b.nodes.push_back(entry.first);
    }
    boundaries.push_back(std::move(b));
  }
  return boundaries;
}

}  // namespace adit::core::meshcheck
