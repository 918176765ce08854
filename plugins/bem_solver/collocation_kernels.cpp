#include "collocation_kernels.h"

#include "far_field_basis.h"

#include <vector>

namespace adit::bem {

namespace {

struct ElementIntegrals {
  Mat3 h[3] = {};      // int N_a T
  Mat3 g = {};         // int U
  Mat3 g_moment = {};  // int U (z - z_centroid)
};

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

// The rule choice of assemble_row(): one point far away, the Duffy map when
// node i is a vertex, graded subdivision otherwise.
void integrate_from_node(const CollocationContext& c, std::uint32_t i, const Element& e,
                         ElementIntegrals& out) {
  const Vec3 x = c.mesh.nodes[i];
  const Vec3 rc = e.centroid - x;
  if (is_far(c, rc, e)) {
    Mat3 U, T;
    kelvin_ut(c.elastic, rc, e.normal, U, T);
    for (int a = 0; a < 3; ++a) add_scaled(out.h[a], T, e.area / 3.0);
    add_scaled(out.g, U, e.area);
    return;
  }
  const Vec3 p[3] = {c.mesh.nodes[e.nodes[0]], c.mesh.nodes[e.nodes[1]], c.mesh.nodes[e.nodes[2]]};
  Mat3 g[3] = {};
  auto accumulate = [&](const Bary& N, Vec3 y, double w) {
    Mat3 U, T;
    kelvin_ut(c.elastic, y - x, e.normal, U, T);
    for (int a = 0; a < 3; ++a) {
      add_scaled(out.h[a], T, N[a] * w);
      add_scaled(g[a], U, N[a] * w);
    }
  };
  integrate_near(c, i, e, p, accumulate);
  for (int a = 0; a < 3; ++a) {
    add_scaled(out.g, g[a], 1.0);
    add_scaled(out.g_moment, g[a], p[a].z - e.centroid.z);
  }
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

// int U and int U (z - z_centroid) over element e from node i alone: what
// a strip of the load operator needs (out.h stays zero).
void loads_from_node(const CollocationContext& c, std::uint32_t i, const Element& e,
                     ElementIntegrals& out) {
  const Vec3 x = c.mesh.nodes[i];
  const Vec3 rc = e.centroid - x;
  if (is_far(c, rc, e)) {
    Mat3 U;
    kelvin_u(c.elastic, rc, U);
    add_scaled(out.g, U, e.area);
    return;
  }
  const Vec3 p[3] = {c.mesh.nodes[e.nodes[0]], c.mesh.nodes[e.nodes[1]], c.mesh.nodes[e.nodes[2]]};
  Mat3 g[3] = {};
  auto accumulate = [&](const Bary& N, Vec3 y, double w) {
    Mat3 U;
    kelvin_u(c.elastic, y - x, U);
    for (int a = 0; a < 3; ++a) add_scaled(g[a], U, N[a] * w);
  };
  integrate_near(c, i, e, p, accumulate);
  for (int a = 0; a < 3; ++a) {
    add_scaled(out.g, g[a], 1.0);
    add_scaled(out.g_moment, g[a], p[a].z - e.centroid.z);
  }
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

// out(row + r, col + k) += sum_c g_rc D(6e + c, k) + g_moment_rc D(6e + 3 + c, k).
void add_loads(const ElementIntegrals& in, const Eigen::MatrixXd& D, std::uint32_t e,
               Eigen::Ref<Eigen::MatrixXd> out, Eigen::Index row, Eigen::Index col) {
  for (int k = 0; k < kBasisCount; ++k)
    for (int r = 0; r < 3; ++r) {
      double sum = 0;
      for (int c = 0; c < 3; ++c)
        sum += in.g[3 * r + c] * D(6 * e + c, k) + in.g_moment[3 * r + c] * D(6 * e + 3 + c, k);
      out(row + r, col + k) += sum;
    }
}

}  // namespace

void TractionKernel::dense_block_with_loads(const Cluster& rows, const Cluster& cols,
                                            const Eigen::MatrixXd& densities,
                                            Eigen::Ref<Eigen::MatrixXd> h_out,
                                            Eigen::Ref<Eigen::MatrixXd> loads) const {
  h_out.setZero();
  thread_local ElementStamps stamps;
  for (std::uint32_t p = rows.begin; p < rows.end; ++p) {
    const std::uint32_t i = nodes_.order[p];
    const Eigen::Index row = 3 * Eigen::Index(p - rows.begin);
    stamps.start(c_.mesh.elements.size());
    for (std::uint32_t q = cols.begin; q < cols.end; ++q)
      for (std::uint32_t ei : c_.mesh.node_elements[nodes_.order[q]]) {
        if (!stamps.first_visit(ei)) continue;
        const Element& e = c_.mesh.elements[ei];
        ElementIntegrals in;
        integrate_from_node(c_, i, e, in);
        for (int a = 0; a < 3; ++a) {
          const std::uint32_t j = e.nodes[a], pos = nodes_.position[j];
          if (j == i || pos < cols.begin || pos >= cols.end) continue;
          put(in.h[a], h_out, row, 3 * (pos - cols.begin), true);
        }
        const std::uint32_t owner = nodes_.position[e.nodes[0]];
        if (owner >= cols.begin && owner < cols.end) add_loads(in, densities, ei, loads, row, 0);
      }
  }
}

void TractionKernel::row_strip(std::uint32_t row_position, const Cluster& cols,
                               Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  const std::uint32_t i = nodes_.order[row_position];
  thread_local ElementStamps stamps;
  stamps.start(c_.mesh.elements.size());
  // Each element touching the column cluster is integrated once and
  // scattered to its vertices inside the cluster.
  for (std::uint32_t q = cols.begin; q < cols.end; ++q)
    for (std::uint32_t ei : c_.mesh.node_elements[nodes_.order[q]]) {
      if (!stamps.first_visit(ei)) continue;
      const Element& e = c_.mesh.elements[ei];
      Mat3 h[3];
      traction_from_node(c_, i, e, h);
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
  for (std::uint32_t q = rows.begin; q < rows.end; ++q) {
    const std::uint32_t i = nodes_.order[q];
    if (i == j) continue;
    for (std::uint32_t ei : c_.mesh.node_elements[j]) {
      const Element& e = c_.mesh.elements[ei];
      Mat3 h[3];
      traction_from_node(c_, i, e, h);
      for (int a = 0; a < 3; ++a)
        if (e.nodes[a] == j) put(h[a], out, 3 * (q - rows.begin), 0, true);
    }
  }
}

LoadKernel::LoadKernel(CollocationContext context, const ClusterTree& nodes,
                       const Eigen::MatrixXd& densities)
    : c_(context), nodes_(nodes), densities_(densities), owned_(context.mesh.nodes.size()) {
  for (std::uint32_t e = 0; e < c_.mesh.elements.size(); ++e)
    owned_[c_.mesh.elements[e].nodes[0]].push_back(e);
}

void LoadKernel::row_strip(std::uint32_t row_position, const Cluster& cols,
                           Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  const std::uint32_t i = nodes_.order[row_position];
  for (std::uint32_t q = cols.begin; q < cols.end; ++q)
    for (std::uint32_t e : owned_[nodes_.order[q]]) {
      ElementIntegrals in;
      loads_from_node(c_, i, c_.mesh.elements[e], in);
      add_loads(in, densities_, e, out, 0, 12 * (q - cols.begin));
    }
}

void LoadKernel::col_strip(std::uint32_t col_position, const Cluster& rows,
                           Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  const std::uint32_t j = nodes_.order[col_position];
  for (std::uint32_t p = rows.begin; p < rows.end; ++p)
    for (std::uint32_t e : owned_[j]) {
      ElementIntegrals in;
      loads_from_node(c_, nodes_.order[p], c_.mesh.elements[e], in);
      add_loads(in, densities_, e, out, 3 * (p - rows.begin), 0);
    }
}

Eigen::MatrixXd basis_densities(const BoundaryMesh& mesh) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(6 * mesh.elements.size(), kBasisCount);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const Element& el = mesh.elements[e];
    const double n[3] = {el.normal.x, el.normal.y, el.normal.z};
    for (int k = 0; k < 6; ++k) {
      const Mat3 E = full_from_sym(unit_tensor(k));
      for (int c = 0; c < 3; ++c) {
        double en = 0;
        for (int q = 0; q < 3; ++q) en += E[3 * c + q] * n[q];
        D(6 * e + c, k) = -en;                     // t = -E_k n
        D(6 * e + c, k + 6) = el.centroid.z * en;  // t = E_k n z: centroid part
        D(6 * e + 3 + c, k + 6) = en;              // and the part linear about it
      }
    }
  }
  return D;
}

}  // namespace adit::bem
