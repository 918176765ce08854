#include "fast_field.h"

#include "chebyshev_box.h"
#include "cluster_tree.h"
#include "far_pairs.h"
#include "parallel.h"
#include "point_source.h"

#include <algorithm>
#include <cmath>

namespace adit::bem {

namespace {

void add_raw(const RawEvaluation& from, double w, RawEvaluation& to) {
  for (int c = 0; c < 6; ++c) to.stress[c] += w * from.stress[c];
  to.displacement = to.displacement + w * from.displacement;
  to.winding += w * from.winding;
}

}  // namespace

int chebyshev_points_for(double tolerance) {
  // Measured against the direct sums at eta = 1 (fast_field_test.cpp, two
  // spheres): largest stress error 2.4e-4 of the far field with 3 points,
  // about 5.5 times less with each further point. Aim at 5 x tolerance:
  // the far pairs are a part of each point's field.
  const double p = 3.0 + std::ceil(std::log(2.4e-4 / (5.0 * tolerance)) / std::log(5.5));
  return static_cast<int>(std::clamp(p, 2.0, 10.0));
}

std::vector<PointEvaluation> evaluate_points_fast(
    const BoundaryMesh& mesh, const ElasticConstants& elastic, const CurrentBoundaryState& state,
    const EvaluationSettings& evaluation, const std::vector<Vec3>& points,
    const FastFieldSettings& settings, Progress& progress) {
  const QuadratureSettings& quad = evaluation.quadrature;
  std::vector<Vec3> centroids(mesh.elements.size());
  std::vector<Box> element_boxes(mesh.elements.size()), point_boxes(points.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    centroids[e] = mesh.elements[e].centroid;
    for (std::uint32_t v : mesh.elements[e].nodes) element_boxes[e].add(mesh.nodes[v]);
  }
  for (std::size_t p = 0; p < points.size(); ++p) point_boxes[p].add(points[p]);
  const ClusterTree elements =
      build_cluster_tree(centroids, element_boxes, settings.element_leaf_size);
  const ClusterTree targets = build_cluster_tree(points, point_boxes, settings.target_leaf_size);
  const std::vector<double> largest = largest_elements(mesh, elements);
  auto id_of = [&](const Cluster& c) { return &c - elements.clusters.data(); };
  // Far: every element beyond the one-point ratio of every point (so the
  // direct sums use that rule too, and no far element can be the nearest
  // one of a point that needs the near-wall blend), and well separated.
  const double far_ratio = std::max(quad.far_ratio, evaluation.blend_fraction + 1.5);
  auto admissible = [&](const Cluster& a, const Cluster& b) {
    const double dist = a.box.distance(b.support);
    return dist > 0 && dist >= far_ratio * largest[id_of(b)] &&
           std::max(a.box.diameter(), b.support.diameter()) <= settings.eta * dist;
  };
  const int p = settings.chebyshev_points > 0 ? settings.chebyshev_points
                                              : chebyshev_points_for(settings.tolerance);
  const int n_nodes = p * p * p;
  // Pairs of about equal size: the larger of the two clusters is split
  // (the grid's tree is much deeper than the elements').
  const FarPairPlan plan = plan_far_pairs(targets, elements, admissible, n_nodes);
  const auto& near_of = plan.near_of;
  const auto& far_of = plan.far_of;
  const auto& needs_sources = plan.needs_sources;
  const auto& has_local = plan.has_local;

  // Chebyshev sources of the element clusters that need them.
  std::vector<PointSource> element_source(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    element_source[e] = point_source(state.far[e]);
  std::vector<std::vector<PointSource>> cluster_sources(elements.clusters.size());
  std::vector<int> source_clusters;
  for (std::size_t c = 0; c < elements.clusters.size(); ++c)
    if (needs_sources[c]) source_clusters.push_back(static_cast<int>(c));
  parallel_chunks(source_clusters.size(), settings.threads, progress, "gathering far-field sources",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    std::vector<double> w(n_nodes);
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const Cluster& c = elements.clusters[source_clusters[k]];
                      const ChebyshevBox box(c.box, p);
                      std::vector<PointSource>& out = cluster_sources[source_clusters[k]];
                      out.assign(n_nodes, PointSource{});
                      for (int m = 0; m < n_nodes; ++m) out[m].position = box.node(m);
                      for (std::uint32_t q = c.begin; q < c.end; ++q) {
                        const PointSource& s = element_source[elements.order[q]];
                        box.weights(s.position, w.data());
                        for (int m = 0; m < n_nodes; ++m) out[m].add_scaled(s, w[m]);
                      }
                      ++counter.done;
                    }
                  });

  // Fields at the Chebyshev nodes of target clusters, from their far pairs.
  std::vector<std::vector<RawEvaluation>> local(targets.clusters.size());
  std::vector<int> local_clusters;
  for (std::size_t c = 0; c < targets.clusters.size(); ++c)
    if (has_local[c]) local_clusters.push_back(static_cast<int>(c));
  parallel_chunks(local_clusters.size(), settings.threads, progress, "evaluating the far field",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const int b = local_clusters[k];
                      const ChebyshevBox box(targets.clusters[b].box, p);
                      std::vector<RawEvaluation>& out = local[b];
                      out.assign(n_nodes, RawEvaluation{});
                      for (const FarPair& pair : far_of[b]) {
                        const Cluster& c = elements.clusters[pair.cluster];
                        if (pair.mode == FarMode::Targets) {
                          for (int m = 0; m < n_nodes; ++m) {
                            const Vec3 x = box.node(m);
                            for (std::uint32_t q = c.begin; q < c.end; ++q)
                              add_far(elastic, state.far[elements.order[q]], x, out[m]);
                          }
                        } else if (pair.mode == FarMode::Both) {
                          const std::vector<PointSource>& sources = cluster_sources[pair.cluster];
                          for (int m = 0; m < n_nodes; ++m) {
                            const Vec3 x = box.node(m);
                            for (const PointSource& s : sources)
                              add_point_source(elastic, s.strength, s.position, x, out[m]);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });

  // Each target leaf sums, point by point in a fixed order: its near pairs,
  // then from the root down the direct and source-side far pairs of every
  // cluster containing it, and the interpolated fields of those clusters.
  const std::vector<int> parent = parents_of(targets);
  std::vector<RawEvaluation> raw(points.size());
  parallel_chunks(targets.leaves.size(), settings.threads, progress, "evaluating stresses",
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
                        const std::uint32_t point = targets.order[pos];
                        const Vec3 x = points[point];
                        RawEvaluation& r = raw[point];
                        for (int col : near_of[leaf]) {
                          const Cluster& c = elements.clusters[col];
                          for (std::uint32_t q = c.begin; q < c.end; ++q)
                            add_element(mesh, elastic, state, quad, x, elements.order[q], r);
                        }
                        for (int b : chain) {
                          for (const FarPair& pair : far_of[b]) {
                            const Cluster& c = elements.clusters[pair.cluster];
                            if (pair.mode == FarMode::Direct) {
                              for (std::uint32_t q = c.begin; q < c.end; ++q)
                                add_far(elastic, state.far[elements.order[q]], x, r);
                            } else if (pair.mode == FarMode::Sources) {
                              for (const PointSource& s : cluster_sources[pair.cluster])
                                add_point_source(elastic, s.strength, s.position, x, r);
                            }
                          }
                          if (has_local[b]) {
                            const ChebyshevBox box(targets.clusters[b].box, p);
                            box.weights(x, w.data());
                            for (int m = 0; m < n_nodes; ++m) add_raw(local[b][m], w[m], r);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });

  std::vector<PointEvaluation> results(points.size());
  parallel_chunks(points.size(), settings.threads, progress, "blending stresses at the walls",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t q = begin; q < end && !counter.stop; ++q) {
                      results[q] = finish_point(mesh, elastic, state, evaluation, raw[q]);
                      ++counter.done;
                    }
                  });
  return results;
}

}  // namespace adit::bem
