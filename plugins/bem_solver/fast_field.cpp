#include "fast_field.h"

#include "cluster_tree.h"
#include "low_rank.h"
#include "parallel.h"
#include "triangle_quadrature.h"

#include <algorithm>
#include <cmath>

namespace adit::bem {

namespace {

constexpr int kOutputs = 10;  // stress (6), displacement (3), winding number
constexpr double kExpectedRank = 30;  // of a far block at the default tolerance

// One element's field at one point with a fixed rule: the one-point rule
// of add_far(), or the 3-point rule of add_element()'s middle range.
struct FixedRuleField {
  const BoundaryMesh& mesh;
  const ElasticConstants& elastic;
  const CurrentBoundaryState& state;
  bool one_point = true;

  void add(std::size_t ei, Vec3 x, RawEvaluation& out) const {
    if (one_point) return add_far(elastic, state.far[ei], x, out);
    const Element& e = mesh.elements[ei];
    const Vec3 p[3] = {mesh.nodes[e.nodes[0]], mesh.nodes[e.nodes[1]], mesh.nodes[e.nodes[2]]};
    const Vec3 u[3] = {state.displacement[e.nodes[0]], state.displacement[e.nodes[1]], state.displacement[e.nodes[2]]};
    const std::array<Vec3, 3>& t = state.traction[ei];
    const double four_pi = 4.0 * 3.14159265358979323846;
    for (const TrianglePoint& q : triangle_rule_3()) {
      const Bary& N = q.bary;
      const Vec3 y = N[0] * p[0] + N[1] * p[1] + N[2] * p[2], r = y - x;
      const double w = q.weight * e.area;
      const Vec3 tq = N[0] * t[0] + N[1] * t[1] + N[2] * t[2];
      const Vec3 uq = N[0] * u[0] + N[1] * u[1] + N[2] * u[2];
      somigliana_stress(elastic, r, e.normal, tq, uq, w, out.stress);
      somigliana_displacement(elastic, r, e.normal, tq, uq, w, out.displacement);
      const double r2 = dot(r, r);
      out.winding -= w * dot(r, e.normal) / (r2 * std::sqrt(r2) * four_pi);
    }
  }
};

void write_outputs(const RawEvaluation& r, Eigen::Ref<Eigen::MatrixXd> out, Eigen::Index row, Eigen::Index col) {
  for (int c = 0; c < 6; ++c) out(row + c, col) = r.stress[c];
  out(row + 6, col) = r.displacement.x;
  out(row + 7, col) = r.displacement.y;
  out(row + 8, col) = r.displacement.z;
  out(row + 9, col) = r.winding;
}

// Rows: target points (kOutputs each); columns: elements (their field
// with the current boundary state).
class ElementFieldKernel final : public StripKernel {
 public:
  ElementFieldKernel(FixedRuleField field, const std::vector<Vec3>& points, const ClusterTree& targets,
                     const ClusterTree& elements)
      : field_(field), points_(points), targets_(targets), elements_(elements) {}
  int row_dofs() const override { return kOutputs; }
  int col_dofs() const override { return 1; }
  void row_strip(std::uint32_t p, const Cluster& cols, Eigen::Ref<Eigen::MatrixXd> out) const override {
    const Vec3 x = points_[targets_.order[p]];
    for (std::uint32_t q = cols.begin; q < cols.end; ++q) {
      RawEvaluation r;
      field_.add(elements_.order[q], x, r);
      write_outputs(r, out, 0, q - cols.begin);
    }
  }
  void col_strip(std::uint32_t q, const Cluster& rows, Eigen::Ref<Eigen::MatrixXd> out) const override {
    const std::size_t ei = elements_.order[q];
    for (std::uint32_t p = rows.begin; p < rows.end; ++p) {
      RawEvaluation r;
      field_.add(ei, points_[targets_.order[p]], r);
      write_outputs(r, out, kOutputs * (p - rows.begin), 0);
    }
  }

 private:
  FixedRuleField field_;
  const std::vector<Vec3>& points_;
  const ClusterTree& targets_;
  const ClusterTree& elements_;
};

void add_outputs(const double* y, RawEvaluation& r) {
  for (int c = 0; c < 6; ++c) r.stress[c] += y[c];
  r.displacement = r.displacement + Vec3{y[6], y[7], y[8]};
  r.winding += y[9];
}

}  // namespace

std::vector<PointEvaluation> evaluate_points_fast(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                                                  const CurrentBoundaryState& state,
                                                  const EvaluationSettings& evaluation,
                                                  const std::vector<Vec3>& points, const FastFieldSettings& settings,
                                                  Progress& progress) {
  const QuadratureSettings& quad = evaluation.quadrature;
  std::vector<Vec3> centroids(mesh.elements.size());
  std::vector<Box> element_boxes(mesh.elements.size()), point_boxes(points.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    centroids[e] = mesh.elements[e].centroid;
    for (std::uint32_t v : mesh.elements[e].nodes) element_boxes[e].add(mesh.nodes[v]);
  }
  for (std::size_t p = 0; p < points.size(); ++p) point_boxes[p].add(points[p]);
  const ClusterTree elements = build_cluster_tree(centroids, element_boxes, 32);
  const ClusterTree targets = build_cluster_tree(points, point_boxes, settings.target_leaf_size);
  std::vector<double> largest(elements.clusters.size(), 0);  // element size
  for (std::size_t c = 0; c < elements.clusters.size(); ++c)
    for (std::uint32_t q = elements.clusters[c].begin; q < elements.clusters[c].end; ++q)
      largest[c] = std::max(largest[c], mesh.elements[elements.order[q]].size);
  auto id_of = [&](const Cluster& c) { return &c - elements.clusters.data(); };
  // Far enough that every pair gets the 3- or 1-point rule and no element
  // can be the nearest one of a point that needs the near-wall blend.
  const double min_ratio = std::max(quad.mid_ratio, evaluation.blend_fraction + 1.5);
  const std::vector<BlockLeaf> leaves =
      build_block_leaves(targets, elements, [&](const Cluster& a, const Cluster& b) {
        const double dist = a.box.distance(b.support);
        return dist >= min_ratio * largest[id_of(b)] && dist > 0 &&
               std::min(a.box.diameter(), b.support.diameter()) <= settings.eta * dist;
      });

  std::vector<RawEvaluation> raw(points.size());
  // Near pairs, by target leaf (each owns its points): direct integrals.
  std::vector<std::vector<int>> near_columns(targets.clusters.size());
  std::vector<const BlockLeaf*> far_blocks;
  for (const BlockLeaf& l : leaves) {
    if (l.admissible)
      far_blocks.push_back(&l);
    else
      near_columns[l.row].push_back(l.col);
  }
  std::vector<int> near_rows;
  for (std::size_t r = 0; r < near_columns.size(); ++r)
    if (!near_columns[r].empty()) near_rows.push_back(static_cast<int>(r));
  parallel_chunks(near_rows.size(), settings.threads, progress, "evaluating stresses near the walls",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const Cluster& t = targets.clusters[near_rows[k]];
                      for (std::uint32_t p = t.begin; p < t.end; ++p) {
                        const std::uint32_t point = targets.order[p];
                        for (int col : near_columns[near_rows[k]]) {
                          const Cluster& c = elements.clusters[col];
                          for (std::uint32_t q = c.begin; q < c.end; ++q)
                            add_element(mesh, elastic, state, quad, points[point], elements.order[q], raw[point]);
                        }
                      }
                      ++counter.done;
                    }
                  });

  // Far blocks in batches: each built and applied alone, then added in
  // block order (deterministic).
  const std::size_t batch = 512;
  std::vector<Eigen::VectorXd> sums;
  for (std::size_t first = 0; first < far_blocks.size(); first += batch) {
    const std::size_t count = std::min(batch, far_blocks.size() - first);
    sums.assign(count, Eigen::VectorXd());
    parallel_chunks(count, settings.threads, progress, "evaluating stresses in the rock",
                    [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                      for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                        const BlockLeaf& l = *far_blocks[first + k];
                        const Cluster& t = targets.clusters[l.row];
                        const Cluster& c = elements.clusters[l.col];
                        const bool one_point = t.box.distance(c.support) >= quad.far_ratio * largest[l.col];
                        const ElementFieldKernel kernel({mesh, elastic, state, one_point}, points, targets, elements);
                        const Eigen::Index m = kOutputs * Eigen::Index(t.size()), n = c.size();
                        // Small blocks: ACA's k (m + n) kernel calls would cost more than the m n of the sums.
                        if (kExpectedRank * double(t.size() + n) >= double(t.size()) * n) {
                          sums[k].resize(m);
                          const FixedRuleField field{mesh, elastic, state, one_point};
                          for (std::uint32_t p = t.begin; p < t.end; ++p) {
                            RawEvaluation r;
                            for (std::uint32_t q = c.begin; q < c.end; ++q)
                              field.add(elements.order[q], points[targets.order[p]], r);
                            write_outputs(r, sums[k], kOutputs * (p - t.begin), 0);
                          }
                          ++counter.done;
                          continue;
                        }
                        LowRank lr;
                        if (cross_approximation(kernel, t, c, settings.tolerance, (m * n) / (m + n), lr)) {
                          sums[k] = lr.U * lr.V.colwise().sum().transpose();
                        } else {
                          Eigen::MatrixXd dense(m, n);
                          for (std::uint32_t p = t.begin; p < t.end; ++p)
                            kernel.row_strip(p, c, dense.middleRows(kOutputs * (p - t.begin), kOutputs));
                          sums[k] = dense.rowwise().sum();
                        }
                        ++counter.done;
                      }
                    });
    for (std::size_t k = 0; k < count; ++k) {
      const Cluster& t = targets.clusters[far_blocks[first + k]->row];
      for (std::uint32_t p = t.begin; p < t.end; ++p)
        add_outputs(sums[k].data() + kOutputs * (p - t.begin), raw[targets.order[p]]);
    }
  }

  std::vector<PointEvaluation> results(points.size());
  parallel_chunks(points.size(), settings.threads, progress, "blending stresses at the walls",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t p = begin; p < end && !counter.stop; ++p) {
                      results[p] = finish_point(mesh, elastic, state, evaluation, raw[p]);
                      ++counter.done;
                    }
                  });
  return results;
}

}  // namespace adit::bem
