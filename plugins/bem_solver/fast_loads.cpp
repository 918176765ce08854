#include "fast_loads.h"

#include "chebyshev_box.h"
#include "cluster_tree.h"
#include "collocation_kernels.h"
#include "far_pairs.h"
#include "far_field_basis.h"
#include "parallel.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace adit::bem {

namespace {

// Twelve displacement vectors (basis k, component r at 3 k + r), or the
// twelve point loads of one source laid out alike.
using Loads = std::array<double, 3 * kBasisCount>;

// E_k n for the six unit tensors (xx, yy, zz, xy, yz, zx).
std::array<Vec3, 6> unit_tractions(Vec3 n) {
  return {Vec3{n.x, 0, 0},   Vec3{0, n.y, 0},   Vec3{0, 0, n.z},
          Vec3{n.y, n.x, 0}, Vec3{0, n.z, n.y}, Vec3{n.z, 0, n.x}};
}

// out += the loads of integrals g = int U and g_z = int U z over an element
// with normal n: t_k = -E_k n, and t_{k+6} = E_k n z (far_field_basis.h).
void add_basis_loads(const Mat3& g, const Mat3& g_z, Vec3 n, Loads& out) {
  const std::array<Vec3, 6> en = unit_tractions(n);
  for (int k = 0; k < 6; ++k) {
    const Vec3 a = mul(g, en[k]), b = mul(g_z, en[k]);
    for (int r = 0; r < 3; ++r) {
      out[3 * k + r] -= component(a, r);
      out[3 * (k + 6) + r] += component(b, r);
    }
  }
}

// The twelve point loads of an element's one-point rule.
Loads point_loads(const Element& e) {
  Loads s{};
  const std::array<Vec3, 6> en = unit_tractions(e.normal);
  for (int k = 0; k < 6; ++k)
    for (int r = 0; r < 3; ++r) {
      s[3 * k + r] = -e.area * component(en[k], r);
      s[3 * (k + 6) + r] = e.area * e.centroid.z * component(en[k], r);
    }
  return s;
}

// out += U(y - x) s for the twelve loads s at y.
void add_point_loads(const ElasticConstants& c, const Loads& s, Vec3 y, Vec3 x, Loads& out) {
  const Vec3 r = y - x;
  const double inv_r = 1.0 / std::sqrt(dot(r, r));
  const double d[3] = {r.x * inv_r, r.y * inv_r, r.z * inv_r};
  const double fu = c.cu * inv_r, a = fu * (3.0 - 4.0 * c.nu);
  for (int k = 0; k < kBasisCount; ++k) {
    const double* v = s.data() + 3 * k;
    const double ds = fu * (d[0] * v[0] + d[1] * v[1] + d[2] * v[2]);
    for (int i = 0; i < 3; ++i) out[3 * k + i] += a * v[i] + ds * d[i];
  }
}

void add_scaled(Loads& to, const Loads& from, double w) {
  for (std::size_t k = 0; k < to.size(); ++k) to[k] += w * from[k];
}

}  // namespace

int load_chebyshev_points_for(double tolerance) {
  // Measured against the dense right-hand side at eta = 1
  // (fast_loads_test.cpp, a sphere and a tunnel): largest column error
  // 7.2e-4 with 3 points, 20 to 100 times less with each further point.
  const double p = 3.0 + std::ceil(std::log(7.2e-4 / tolerance) / std::log(20.0));
  return static_cast<int>(std::clamp(p, 2.0, 10.0));
}

Eigen::MatrixXd fast_loads(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                           const QuadratureSettings& quadrature, const FastLoadSettings& settings,
                           Progress& progress) {
  const CollocationContext context{mesh, elastic, quadrature};
  std::vector<Vec3> centroids(mesh.elements.size());
  std::vector<Box> centroid_boxes(mesh.elements.size()), node_boxes(mesh.nodes.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    centroids[e] = mesh.elements[e].centroid;
    centroid_boxes[e].add(centroids[e]);
  }
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) node_boxes[i].add(mesh.nodes[i]);
  const ClusterTree elements = build_cluster_tree(centroids, centroid_boxes, settings.leaf_size);
  const ClusterTree targets = build_cluster_tree(mesh.nodes, node_boxes, settings.leaf_size);
  const std::vector<double> largest = largest_elements(mesh, elements);
  auto id_of = [&](const Cluster& c) { return &c - elements.clusters.data(); };
  // Far: every element beyond the one-point ratio of every node, and well
  // separated for the interpolation.
  auto admissible = [&](const Cluster& a, const Cluster& b) {
    const double dist = a.box.distance(b.box);
    return dist > 0 && dist >= quadrature.far_ratio * largest[id_of(b)] &&
           std::max(a.box.diameter(), b.box.diameter()) <= settings.eta * dist;
  };
  const int p = settings.chebyshev_points > 0 ? settings.chebyshev_points
                                              : load_chebyshev_points_for(settings.tolerance);
  const int n_nodes = p * p * p;
  const FarPairPlan plan = plan_far_pairs(targets, elements, admissible, n_nodes);
  const auto& near_of = plan.near_of;
  const auto& far_of = plan.far_of;
  const auto& needs_sources = plan.needs_sources;
  const auto& has_local = plan.has_local;

  std::vector<Loads> element_loads(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    element_loads[e] = point_loads(mesh.elements[e]);

  // Chebyshev sources of the element clusters that need them.
  std::vector<std::vector<Loads>> cluster_sources(elements.clusters.size());
  std::vector<std::vector<Vec3>> source_nodes(elements.clusters.size());
  std::vector<int> source_clusters;
  for (std::size_t c = 0; c < elements.clusters.size(); ++c)
    if (needs_sources[c]) source_clusters.push_back(static_cast<int>(c));
  parallel_chunks(source_clusters.size(), settings.threads, progress,
                  "gathering the far-field loads",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    std::vector<double> w(n_nodes);
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const Cluster& c = elements.clusters[source_clusters[k]];
                      const ChebyshevBox box(c.box, p);
                      std::vector<Loads>& out = cluster_sources[source_clusters[k]];
                      out.assign(n_nodes, Loads{});
                      source_nodes[source_clusters[k]].resize(n_nodes);
                      for (int m = 0; m < n_nodes; ++m)
                        source_nodes[source_clusters[k]][m] = box.node(m);
                      for (std::uint32_t q = c.begin; q < c.end; ++q) {
                        const std::uint32_t e = elements.order[q];
                        box.weights(centroids[e], w.data());
                        for (int m = 0; m < n_nodes; ++m)
                          add_scaled(out[m], element_loads[e], w[m]);
                      }
                      ++counter.done;
                    }
                  });

  // Displacements at the Chebyshev nodes of node clusters, from their far pairs.
  std::vector<std::vector<Loads>> local(targets.clusters.size());
  std::vector<int> local_clusters;
  for (std::size_t c = 0; c < targets.clusters.size(); ++c)
    if (has_local[c]) local_clusters.push_back(static_cast<int>(c));
  parallel_chunks(local_clusters.size(), settings.threads, progress,
                  "integrating the far-field loads",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const int b = local_clusters[k];
                      const ChebyshevBox box(targets.clusters[b].box, p);
                      std::vector<Loads>& out = local[b];
                      out.assign(n_nodes, Loads{});
                      for (const FarPair& pair : far_of[b]) {
                        const Cluster& c = elements.clusters[pair.cluster];
                        for (int m = 0; m < n_nodes; ++m) {
                          const Vec3 x = box.node(m);
                          if (pair.mode == FarMode::Targets) {
                            for (std::uint32_t q = c.begin; q < c.end; ++q) {
                              const std::uint32_t e = elements.order[q];
                              add_point_loads(elastic, element_loads[e], centroids[e], x, out[m]);
                            }
                          } else if (pair.mode == FarMode::Both) {
                            const std::vector<Loads>& sources = cluster_sources[pair.cluster];
                            const std::vector<Vec3>& at = source_nodes[pair.cluster];
                            for (int s = 0; s < n_nodes; ++s)
                              add_point_loads(elastic, sources[s], at[s], x, out[m]);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });

  // Each node leaf sums, node by node in a fixed order: its near pairs with
  // the assembly's rules, then from the root down the direct and
  // source-side far pairs of every cluster containing it, and the
  // interpolated displacements of those clusters.
  const std::vector<int> parent = parents_of(targets);
  std::vector<Loads> sums(mesh.nodes.size(), Loads{});
  parallel_chunks(targets.leaves.size(), settings.threads, progress, "integrating the loads",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    std::vector<double> w(n_nodes);
                    std::vector<int> chain;
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const int leaf = targets.leaves[k];
                      chain.clear();
                      for (int c = leaf; c >= 0; c = parent[c]) chain.push_back(c);
                      std::reverse(chain.begin(), chain.end());
                      const Cluster& t = targets.clusters[leaf];
                      for (std::uint32_t pos = t.begin; pos < t.end; ++pos) {
                        const std::uint32_t node = targets.order[pos];
                        const Vec3 x = mesh.nodes[node];
                        Loads& out = sums[node];
                        for (int col : near_of[leaf]) {
                          const Cluster& c = elements.clusters[col];
                          for (std::uint32_t q = c.begin; q < c.end; ++q) {
                            const Element& e = mesh.elements[elements.order[q]];
                            Mat3 g, g_z;
                            single_layer_from_node(context, node, e, g, g_z);
                            add_basis_loads(g, g_z, e.normal, out);
                          }
                        }
                        for (int b : chain) {
                          for (const FarPair& pair : far_of[b]) {
                            const Cluster& c = elements.clusters[pair.cluster];
                            if (pair.mode == FarMode::Direct) {
                              for (std::uint32_t q = c.begin; q < c.end; ++q) {
                                const std::uint32_t e = elements.order[q];
                                add_point_loads(elastic, element_loads[e], centroids[e], x, out);
                              }
                            } else if (pair.mode == FarMode::Sources) {
                              const std::vector<Loads>& sources = cluster_sources[pair.cluster];
                              const std::vector<Vec3>& at = source_nodes[pair.cluster];
                              for (int s = 0; s < n_nodes; ++s)
                                add_point_loads(elastic, sources[s], at[s], x, out);
                            }
                          }
                          if (has_local[b]) {
                            const ChebyshevBox box(targets.clusters[b].box, p);
                            box.weights(x, w.data());
                            for (int m = 0; m < n_nodes; ++m) add_scaled(out, local[b][m], w[m]);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });

  Eigen::MatrixXd B(3 * Eigen::Index(mesh.nodes.size()), kBasisCount);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    for (int k = 0; k < kBasisCount; ++k)
      for (int r = 0; r < 3; ++r) B(3 * Eigen::Index(i) + r, k) = sums[i][3 * k + r];
  return B;
}

}  // namespace adit::bem
