#include "collocation_kernels.h"

#include "far_field_basis.h"
#include "one_point_tractions.h"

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

// A strip's elements in the order they are summed, each with its slot
// among the one-point pairs or kNear (per thread, reused).
struct StripPairs {
  static constexpr std::size_t kNear = ~std::size_t{0}, kSkip = kNear - 1;
  std::vector<std::uint32_t> items;  // elements (row strip) or rows (column strip)
  std::vector<std::size_t> slots;
  OnePointTractions far;
  void clear() {
    items.clear();
    slots.clear();
    far.clear();
  }
  // Queues pair (x, e) as one-point when far enough.
  void add(const CollocationContext& c, std::uint32_t item, Vec3 x, const Element& e) {
    const Vec3 rc = e.centroid - x;
    items.push_back(item);
    slots.push_back(is_far(c, rc, e) ? far.add(rc, e.normal) : kNear);
  }
};

// The one-point rule's share of each vertex, as traction_from_node() forms it.
void one_point_shares(const double* T, double area, Mat3 (&h)[3]) {
  for (int a = 0; a < 3; ++a) {
    h[a] = Mat3{};
    for (int k = 0; k < 9; ++k) h[a][k] += (area / 3.0) * T[k];
  }
}

}  // namespace

// Entries are sums over elements in a fixed order, the one-point ones
// evaluated in batches first (one_point_tractions.h): the same values as
// traction_from_node() for each pair, summed in the same order.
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
  for (std::uint32_t q = cols.begin; q < cols.end; ++q)
    for (std::uint32_t ei : c_.mesh.node_elements[nodes_.order[q]])
      if (stamps.first_visit(ei)) pairs.add(c_, ei, x, c_.mesh.elements[ei]);
  pairs.far.evaluate(c_.elastic);
  for (std::size_t k = 0; k < pairs.items.size(); ++k) {
    const Element& e = c_.mesh.elements[pairs.items[k]];
    Mat3 h[3];
    if (pairs.slots[k] == StripPairs::kNear)
      traction_from_node(c_, i, e, h);
    else
      one_point_shares(pairs.far.slot(pairs.slots[k]), e.area, h);
    for (int a = 0; a < 3; ++a) {
      const std::uint32_t j = e.nodes[a], pos = nodes_.position[j];
      if (j == i || pos < cols.begin || pos >= cols.end) continue;
      put(h[a], out, 0, 3 * (pos - cols.begin), true);
    }
  }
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
    for (std::uint32_t q = rows.begin; q < rows.end; ++q) {
      const std::uint32_t i = nodes_.order[q];
      if (i == j) {
        pairs.items.push_back(i);
        pairs.slots.push_back(StripPairs::kSkip);
      } else {
        pairs.add(c_, i, c_.mesh.nodes[i], e);
      }
    }
    pairs.far.evaluate(c_.elastic);
    for (std::uint32_t q = rows.begin; q < rows.end; ++q) {
      const std::size_t k = q - rows.begin, slot = pairs.slots[k];
      if (slot == StripPairs::kSkip) continue;
      Mat3 h[3];
      if (slot == StripPairs::kNear)
        traction_from_node(c_, pairs.items[k], e, h);
      else
        one_point_shares(pairs.far.slot(slot), e.area, h);
      put(h[vertex], out, 3 * (q - rows.begin), 0, true);
    }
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

}  // namespace adit::bem
