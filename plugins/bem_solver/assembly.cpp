#include "bem_system.h"

#include "far_field_basis.h"
#include "parallel.h"

#include <algorithm>

namespace adit::bem {

namespace {

// Traction moments of one collocation row: the load of every basis case is
// a contraction of these with the unit tensors (see far_field_basis.h).
struct RowMoments {
  double constant[3][3][3] = {};  // sum_e (sum_a G_ea)[r][c] n_e[m]
  double linear[3][3][3] = {};    // sum_e (sum_a G_ea z_a)[r][c] n_e[m]
};

void add_moments(RowMoments& m, const Mat3& g_sum, const Mat3& g_z, Vec3 n) {
  const double nn[3] = {n.x, n.y, n.z};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        m.constant[r][c][k] += g_sum[3 * r + c] * nn[k];
        m.linear[r][c][k] += g_z[3 * r + c] * nn[k];
      }
}

void write_rhs(const RowMoments& m, std::size_t node, Eigen::MatrixXd& rhs) {
  for (int k = 0; k < 6; ++k) {
    const Mat3 E = full_from_sym(unit_tensor(k));
    for (int r = 0; r < 3; ++r) {
      double b_const = 0, b_lin = 0;
      for (int c = 0; c < 3; ++c)
        for (int q = 0; q < 3; ++q) {
          b_const += E[3 * c + q] * m.constant[r][c][q];
          b_lin += E[3 * c + q] * m.linear[r][c][q];
        }
      // t = -sigma n; the linear case has sigma = E_k (-z).
      rhs(3 * node + r, k) = -b_const;
      rhs(3 * node + r, k + 6) = b_lin;
    }
  }
}

void assemble_row(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                  const QuadratureSettings& quad, std::size_t i, BemSystem& system) {
  const Vec3 x = mesh.nodes[i];
  RowMoments moments;
  double* h_rows[3] = {system.H.row(3 * i).data(), system.H.row(3 * i + 1).data(),
                       system.H.row(3 * i + 2).data()};
  for (double* row : h_rows) std::fill_n(row, system.H.cols(), 0.0);
  const double far2 = quad.far_ratio * quad.far_ratio;
  for (const Element& e : mesh.elements) {
    const Vec3 rc = e.centroid - x;
    if (dot(rc, rc) >= far2 * e.size * e.size) {
      // One point at the centroid (N = 1/3 each), written out: most elements are here.
      Mat3 U, T;
      kelvin_ut(elastic, rc, e.normal, U, T);
      const double w = e.area / 3.0;
      for (int a = 0; a < 3; ++a) {
        const std::size_t col = 3 * e.nodes[a];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) h_rows[r][col + c] += w * T[3 * r + c];
      }
      Mat3 g_sum{}, g_z{};
      add_scaled(g_sum, U, e.area);
      add_scaled(g_z, U, e.area * e.centroid.z);  // sum_a N_a z_a = z_centroid
      add_moments(moments, g_sum, g_z, e.normal);
      continue;
    }
    const Vec3 p[3] = {mesh.nodes[e.nodes[0]], mesh.nodes[e.nodes[1]], mesh.nodes[e.nodes[2]]};
    Mat3 h[3] = {}, g[3] = {};
    auto accumulate = [&](const Bary& N, Vec3 y, double w) {
      Mat3 U, T;
      kelvin_ut(elastic, y - x, e.normal, U, T);
      for (int a = 0; a < 3; ++a) {
        add_scaled(h[a], T, N[a] * w);
        add_scaled(g[a], U, N[a] * w);
      }
    };
    int singular = -1;
    for (int a = 0; a < 3; ++a)
      if (e.nodes[a] == i) singular = a;
    if (singular >= 0)
      integrate_element_singular(quad, singular, p, e.area, accumulate);
    else
      integrate_element(quad, x, p, e.area, e.size, accumulate);
    for (int a = 0; a < 3; ++a) {
      if (a == singular) continue;  // the diagonal block comes from the row sum
      const std::size_t col = 3 * e.nodes[a];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) h_rows[r][col + c] += h[a][3 * r + c];
    }
    Mat3 g_sum{}, g_z{};
    for (int a = 0; a < 3; ++a) {
      add_scaled(g_sum, g[a], 1.0);
      add_scaled(g_z, g[a], p[a].z);
    }
    add_moments(moments, g_sum, g_z, e.normal);
  }
  // Exterior domain: c + PV int T = +I, so H_ii = I - sum_{j != i} H_ij.
  const std::size_t n_dof = system.H.cols();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (std::size_t col = c; col < n_dof; col += 3)
        if (col / 3 != i) sum += h_rows[r][col];
      h_rows[r][3 * i + c] = (r == c ? 1.0 : 0.0) - sum;
    }
  write_rhs(moments, i, system.rhs);
}

}  // namespace

BemSystem assemble_system(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                          const QuadratureSettings& quadrature, int threads, Progress& progress) {
  const std::size_t n_dof = 3 * mesh.nodes.size();
  BemSystem system;
  // Each row is zeroed by the thread that assembles it: zeroing and first
  // touching 72 N^2 bytes on one thread took a quarter of the assembly.
  system.H.resize(n_dof, n_dof);
  system.rhs = Eigen::MatrixXd::Zero(n_dof, kBasisCount);
  parallel_chunks(mesh.nodes.size(), threads, progress, "assembling the boundary-element matrix",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t i = begin; i < end && !counter.stop; ++i) {
                      assemble_row(mesh, elastic, quadrature, i, system);
                      ++counter.done;
                    }
                  });
  return system;
}

}  // namespace adit::bem
