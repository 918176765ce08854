#include "fast_field.h"

#include "cluster_tree.h"
#include "far_pair_sum.h"
#include "parallel.h"
#include "point_source.h"

#include <algorithm>
#include <cmath>

namespace adit::bem {

namespace {

// Stress, displacement and winding number at points (far_pair_sum.h).
struct FieldPayload {
  using Source = PointSource;
  using Value = RawEvaluation;
  const BoundaryMesh& mesh;
  const ElasticConstants& elastic;
  const CurrentBoundaryState& state;
  const QuadratureSettings& quad;
  std::vector<PointSource> sources;  // of each element

  FieldPayload(const BoundaryMesh& m, const ElasticConstants& e, const CurrentBoundaryState& s,
               const QuadratureSettings& q)
      : mesh(m), elastic(e), state(s), quad(q), sources(m.elements.size()) {
    for (std::size_t k = 0; k < sources.size(); ++k) sources[k] = point_source(state.far[k]);
  }
  const PointSource& source(std::uint32_t e) const { return sources[e]; }
  void add_source(const PointSource& s, Vec3 x, RawEvaluation& out) const {
    add_point_source(elastic, s.strength, s.position, x, out);
  }
  void add_far(std::uint32_t e, Vec3 x, RawEvaluation& out) const {
    bem::add_far(elastic, state.far[e], x, out);
  }
  void add_near(const std::uint32_t* elements, std::size_t count, std::uint32_t, Vec3 x,
                RawEvaluation& out) const {
    for (std::size_t k = 0; k < count; ++k)
      add_element(mesh, elastic, state, quad, x, elements[k], out);
  }
  static void add_scaled(RawEvaluation& to, const RawEvaluation& from, double w) {
    for (int c = 0; c < 6; ++c) to.stress[c] += w * from.stress[c];
    to.displacement = to.displacement + w * from.displacement;
    to.winding += w * from.winding;
  }
};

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
  const std::vector<RawEvaluation> raw = sum_far_pairs(
      FieldPayload(mesh, elastic, state, quad), targets, points, elements, plan, p,
      settings.threads, progress,
      {"gathering far-field sources", "evaluating the far field", "evaluating stresses"});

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
