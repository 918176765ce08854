#include "collocation_kernels.h"

#include "far_field_basis.h"
#include "kelvin_batch.h"

#include <vector>

namespace adit::bem {

namespace {

// Far enough from the element (centroid offset rc) for its one-point rule.
bool is_far(const CollocationContext& c, Vec3 rc, const Element& e) {
  const double far = c.quadrature.far_ratio;
  return dot(rc, rc) >= far * far * e.size * e.size;
}

// Near rules over element e (corners p) seen from node i: the Duffy map when
// i is a vertex, graded subdivision otherwise.
template <class Accumulate>
void integrate_near(const CollocationContext& c, std::uint32_t i, const Element& e,
                    const Vec3 (&p)[3], Accumulate& accumulate) {
  int singular = -1;
  for (int a = 0; a < 3; ++a)
    if (e.nodes[a] == i) singular = a;
  if (singular >= 0)
    integrate_element_singular(c.quadrature, singular, p, e.area, accumulate);
  else
    integrate_element(c.quadrature, c.mesh.nodes[i], p, e.area, e.size, accumulate);
}

// int N_a T over element e from node i alone: what a strip of H needs.
void traction_from_node(const CollocationContext& c, std::uint32_t i, const Element& e,
                        Mat3 (&h)[3]) {
  h[0] = h[1] = h[2] = Mat3{};
  const Vec3 x = c.mesh.nodes[i];
  const Vec3 rc = e.centroid - x;
  if (is_far(c, rc, e)) {
    Mat3 T;
    kelvin_t(c.elastic, rc, e.normal, T);
    for (int a = 0; a < 3; ++a) add_scaled(h[a], T, e.area / 3.0);
    return;
  }
  const Vec3 p[3] = {c.mesh.nodes[e.nodes[0]], c.mesh.nodes[e.nodes[1]], c.mesh.nodes[e.nodes[2]]};
  auto accumulate = [&](const Bary& N, Vec3 y, double w) {
    Mat3 T;
    kelvin_t(c.elastic, y - x, e.normal, T);
    for (int a = 0; a < 3; ++a) add_scaled(h[a], T, N[a] * w);
  };
  integrate_near(c, i, e, p, accumulate);
}

void put(const Mat3& m, Eigen::Ref<Eigen::MatrixXd> out, Eigen::Index row, Eigen::Index col,
         bool add) {
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) {
      if (add)
        out(row + r, col + q) += m[3 * r + q];
      else
        out(row + r, col + q) = m[3 * r + q];
    }
}

// Marks elements already visited in one strip (per thread, reused).
struct ElementStamps {
  std::vector<std::uint32_t> stamp;
  std::uint32_t current = 0;
  void start(std::size_t elements) {
    if (stamp.size() != elements) stamp.assign(elements, 0), current = 0;
    if (++current == 0) std::fill(stamp.begin(), stamp.end(), 0), current = 1;
  }
  bool first_visit(std::uint32_t e) {
    if (stamp[e] == current) return false;
    stamp[e] = current;
    return true;
  }
};

// Pairs (node, element) in the order they are summed, and how each is
// integrated: its fixed rule's points queued for a batched kernel
// evaluation (kelvin_batch.h), or pair by pair when it is singular or
// subdivided. Per thread, reused.
class StripPairs {
 public:
  void clear() {
    pairs_.clear();
    points_.clear();
    kernels_.clear();
  }
  std::size_t size() const { return pairs_.size(); }
  std::size_t points() const { return points_.size(); }
  std::uint32_t item(std::size_t k) const { return pairs_[k].item; }

  // Element e seen from node i at x, by the rule traction_from_node() and
  // single_layer_from_node() take.
  void add(const CollocationContext& c, std::uint32_t item, std::uint32_t i, Vec3 x,
           const Element& e) {
    const Vec3 rc = e.centroid - x;
    const auto first = static_cast<std::uint32_t>(points_.size());
    if (is_far(c, rc, e)) {
      queue(rc, e.normal, {}, 0);
      pairs_.push_back({Kind::kCentroid, item, first, 1});
      return;
    }
    const Vec3 p[3] = {c.mesh.nodes[e.nodes[0]], c.mesh.nodes[e.nodes[1]],
                       c.mesh.nodes[e.nodes[2]]};
    const bool vertex = e.nodes[0] == i || e.nodes[1] == i || e.nodes[2] == i;
    const std::vector<TrianglePoint>* rule =
        vertex ? nullptr
               : detail::graded_rule(c.quadrature,
                                     detail::graded_ratio(x, p, detail::kWholeTriangle, e.size), 0);
    if (!rule) {
      pairs_.push_back({Kind::kNode, item, 0, 0});
      return;
    }
    auto point = [&](const Bary& N, Vec3 y, double w) { queue(y - x, e.normal, N, w); };
    detail::apply_rule(*rule, p, detail::kWholeTriangle, e.area, point);
    pairs_.push_back({Kind::kRule, item, first, static_cast<std::uint32_t>(rule->size())});
  }

  void evaluate_tractions(const ElasticConstants& elastic) { kernels_.evaluate_tractions(elastic); }
  void evaluate_displacements(const ElasticConstants& elastic) {
    kernels_.evaluate_displacements(elastic);
  }

  // int N_a T over the element of pair k, as traction_from_node() sums it
  // (after evaluate_tractions()).
  void traction_integral(const CollocationContext& c, std::size_t k, std::uint32_t i,
                         const Element& e, Mat3 (&h)[3]) const {
    const Pair& pair = pairs_[k];
    if (pair.kind == Kind::kNode) return traction_from_node(c, i, e, h);
    h[0] = h[1] = h[2] = Mat3{};
    for (std::uint32_t q = pair.first; q < pair.first + pair.count; ++q) {
      const double* T = kernels_.slot(q);
      for (int a = 0; a < 3; ++a) {
        const double s =
            pair.kind == Kind::kCentroid ? e.area / 3.0 : points_[q].N[a] * points_[q].w;
        for (int m = 0; m < 9; ++m) h[a][m] += s * T[m];
      }
    }
  }

  // g = int U and g_z = int U z over the element of pair k, as
  // single_layer_from_node() sums them (after evaluate_displacements()).
  void single_layer(const CollocationContext& c, std::size_t k, std::uint32_t i, const Element& e,
                    Mat3& g, Mat3& g_z) const {
    const Pair& pair = pairs_[k];
    if (pair.kind == Kind::kNode) return single_layer_from_node(c, i, e, g, g_z);
    g = g_z = Mat3{};
    if (pair.kind == Kind::kCentroid) {
      const double* U = kernels_.slot(pair.first);
      for (int m = 0; m < 9; ++m) g[m] += e.area * U[m];
      for (int m = 0; m < 9; ++m) g_z[m] += (e.area * e.centroid.z) * U[m];
      return;
    }
    Mat3 ga[3] = {};
    for (std::uint32_t q = pair.first; q < pair.first + pair.count; ++q) {
      const double* U = kernels_.slot(q);
      for (int a = 0; a < 3; ++a)
        for (int m = 0; m < 9; ++m) ga[a][m] += (points_[q].N[a] * points_[q].w) * U[m];
    }
    for (int a = 0; a < 3; ++a) {
      const double z = c.mesh.nodes[e.nodes[a]].z;
      for (int m = 0; m < 9; ++m) g[m] += 1.0 * ga[a][m];
      for (int m = 0; m < 9; ++m) g_z[m] += z * ga[a][m];
    }
  }

 private:
  enum class Kind : std::uint8_t { kNode, kCentroid, kRule };
  struct Pair {
    Kind kind;
    std::uint32_t item;          // element (row strip) or row (column strip)
    std::uint32_t first, count;  // its points
  };
  struct Point {
    Bary N;
    double w;
  };
  void queue(Vec3 r, Vec3 n, const Bary& N, double w) {
    kernels_.add(r, n);
    points_.push_back({N, w});
  }

  std::vector<Pair> pairs_;
  std::vector<Point> points_;  // one per queued kernel, in slot order
  KelvinBatch kernels_;
};

}  // namespace

// Pairs are queued and summed in chunks of about this many kernel points,
// so the queue stays in cache.
constexpr std::size_t kChunkPoints = 256;

// Entries are sums over elements in a fixed order, the fixed rules' kernels
// evaluated in batches first: the same values as traction_from_node() for
// each pair, summed in the same order.
void TractionKernel::row_strip(std::uint32_t row_position, const Cluster& cols,
                               Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  const std::uint32_t i = nodes_.order[row_position];
  const Vec3 x = c_.mesh.nodes[i];
  thread_local ElementStamps stamps;
  thread_local StripPairs pairs;
  stamps.start(c_.mesh.elements.size());
  pairs.clear();
  // Each element touching the column cluster is integrated once and
  // scattered to its vertices inside the cluster.
  auto sum_queued = [&] {
    pairs.evaluate_tractions(c_.elastic);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Element& e = c_.mesh.elements[pairs.item(k)];
      Mat3 h[3];
      pairs.traction_integral(c_, k, i, e, h);
      for (int a = 0; a < 3; ++a) {
        const std::uint32_t j = e.nodes[a], pos = nodes_.position[j];
        if (j == i || pos < cols.begin || pos >= cols.end) continue;
        put(h[a], out, 0, 3 * (pos - cols.begin), true);
      }
    }
    pairs.clear();
  };
  for (std::uint32_t q = cols.begin; q < cols.end; ++q)
    for (std::uint32_t ei : c_.mesh.node_elements[nodes_.order[q]]) {
      if (!stamps.first_visit(ei)) continue;
      pairs.add(c_, ei, i, x, c_.mesh.elements[ei]);
      if (pairs.points() >= kChunkPoints) sum_queued();
    }
  sum_queued();
}

void TractionKernel::col_strip(std::uint32_t col_position, const Cluster& rows,
                               Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  const std::uint32_t j = nodes_.order[col_position];
  thread_local StripPairs pairs;
  // Element by element over all rows: each row still sums the elements at
  // node j in their order.
  for (std::uint32_t ei : c_.mesh.node_elements[j]) {
    const Element& e = c_.mesh.elements[ei];
    int vertex = 0;
    while (e.nodes[vertex] != j) ++vertex;
    pairs.clear();
    auto sum_queued = [&] {
      pairs.evaluate_tractions(c_.elastic);
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t q = pairs.item(k);
        Mat3 h[3];
        pairs.traction_integral(c_, k, nodes_.order[q], e, h);
        put(h[vertex], out, 3 * Eigen::Index(q - rows.begin), 0, true);
      }
      pairs.clear();
    };
    for (std::uint32_t q = rows.begin; q < rows.end; ++q) {
      const std::uint32_t i = nodes_.order[q];
      if (i == j) continue;
      pairs.add(c_, q, i, c_.mesh.nodes[i], e);
      if (pairs.points() >= kChunkPoints) sum_queued();
    }
    sum_queued();
  }
}

void single_layer_from_node(const CollocationContext& c, std::uint32_t i, const Element& e, Mat3& g,
                            Mat3& g_z) {
  g = g_z = Mat3{};
  const Vec3 x = c.mesh.nodes[i];
  const Vec3 rc = e.centroid - x;
  if (is_far(c, rc, e)) {
    Mat3 U;
    kelvin_u(c.elastic, rc, U);
    add_scaled(g, U, e.area);
    add_scaled(g_z, U, e.area * e.centroid.z);  // sum_a N_a z_a = z_centroid
    return;
  }
  const Vec3 p[3] = {c.mesh.nodes[e.nodes[0]], c.mesh.nodes[e.nodes[1]], c.mesh.nodes[e.nodes[2]]};
  Mat3 ga[3] = {};
  auto accumulate = [&](const Bary& N, Vec3 y, double w) {
    Mat3 U;
    kelvin_u(c.elastic, y - x, U);
    for (int a = 0; a < 3; ++a) add_scaled(ga[a], U, N[a] * w);
  };
  integrate_near(c, i, e, p, accumulate);
  for (int a = 0; a < 3; ++a) {
    add_scaled(g, ga[a], 1.0);
    add_scaled(g_z, ga[a], p[a].z);
  }
}

void single_layers_from_node(const CollocationContext& c, std::uint32_t i,
                             const std::uint32_t* elements, std::size_t count, std::vector<Mat3>& g,
                             std::vector<Mat3>& g_z) {
  g.resize(count);
  g_z.resize(count);
  thread_local StripPairs pairs;
  const Vec3 x = c.mesh.nodes[i];
  std::size_t done = 0;
  auto sum_queued = [&] {
    pairs.evaluate_displacements(c.elastic);
    for (std::size_t k = 0; k < pairs.size(); ++k, ++done)
      pairs.single_layer(c, k, i, c.mesh.elements[pairs.item(k)], g[done], g_z[done]);
    pairs.clear();
  };
  pairs.clear();
  for (std::size_t k = 0; k < count; ++k) {
    pairs.add(c, elements[k], i, x, c.mesh.elements[elements[k]]);
    if (pairs.points() >= kChunkPoints) sum_queued();
  }
  sum_queued();
}

}  // namespace adit::bem
