#include "fast_loads.h"

#include "cluster_tree.h"
#include "collocation_kernels.h"
#include "far_field_basis.h"
#include "far_pair_sum.h"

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

void add_loads(Loads& to, const Loads& from, double w) {
  for (std::size_t k = 0; k < to.size(); ++k) to[k] += w * from[k];
}

// The twelve loads at the nodes (far_pair_sum.h): point loads of the
// elements' one-point rules far away, the dense assembly's rules near.
struct LoadPayload {
  struct Source {
    Vec3 position;
    Loads strength{};
    void add_scaled(const Source& s, double w) { add_loads(strength, s.strength, w); }
  };
  using Value = Loads;
  const CollocationContext& context;
  std::vector<Source> sources;  // of each element, at its centroid

  explicit LoadPayload(const CollocationContext& c) : context(c), sources(c.mesh.elements.size()) {
    for (std::size_t e = 0; e < sources.size(); ++e)
      sources[e] = {c.mesh.elements[e].centroid, point_loads(c.mesh.elements[e])};
  }
  const Source& source(std::uint32_t e) const { return sources[e]; }
  void add_source(const Source& s, Vec3 x, Loads& out) const {
    add_point_loads(context.elastic, s.strength, s.position, x, out);
  }
  void add_far(std::uint32_t e, Vec3 x, Loads& out) const { add_source(sources[e], x, out); }
  void add_near(const std::uint32_t* elements, std::size_t count, std::uint32_t node, Vec3,
                Loads& out) const {
    thread_local std::vector<Mat3> g, g_z;
    single_layers_from_node(context, node, elements, count, g, g_z);
    for (std::size_t k = 0; k < count; ++k)
      add_basis_loads(g[k], g_z[k], context.mesh.elements[elements[k]].normal, out);
  }
  static void add_scaled(Loads& to, const Loads& from, double w) { add_loads(to, from, w); }
};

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
  const std::vector<Loads> sums = sum_far_pairs(
      LoadPayload(context), targets, mesh.nodes, elements, plan, p, settings.threads, progress,
      {"gathering the far-field loads", "integrating the far-field loads",
       "integrating the loads"});

  Eigen::MatrixXd B(3 * Eigen::Index(mesh.nodes.size()), kBasisCount);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    for (int k = 0; k < kBasisCount; ++k)
      for (int r = 0; r < 3; ++r) B(3 * Eigen::Index(i) + r, k) = sums[i][3 * k + r];
  return B;
}

}  // namespace adit::bem
