#include "wall_stress.h"

#include <algorithm>
#include <cmath>

namespace adit::bem {

Vec3 basis_traction(const BoundaryMesh& mesh, const Element& e, int a, int k) {
  const Mat3 E = full_from_sym(unit_tensor(k % 6));
  const Vec3 en = mul(E, e.normal);
  // Constant case: t = -E n. Linear case: sigma = E (-z), so t = z E n.
  return k < 6 ? -1.0 * en : mesh.nodes[e.nodes[a]].z * en;
}

namespace {

Sym element_stress(const BoundaryMesh& mesh, const ElasticConstants& c, const Element& e,
                   const BasisDisplacements& u, int k) {
  const Vec3 p0 = mesh.nodes[e.nodes[0]];
  const Vec3 n = e.normal;
  const Vec3 e1 = normalized(mesh.nodes[e.nodes[1]] - p0);
  const Vec3 e2 = cross(n, e1);
  double x[3], y[3];
  for (int a = 0; a < 3; ++a) {
    const Vec3 d = mesh.nodes[e.nodes[a]] - p0;
    x[a] = dot(d, e1);
    y[a] = dot(d, e2);
  }
  const double two_a = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  Vec3 du1, du2;  // displacement derivatives along e1 and e2
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    const double dNdx = (y[b] - y[d]) / two_a, dNdy = (x[d] - x[b]) / two_a;
    const Vec3 ua{u.at(e.nodes[a], 0, k), u.at(e.nodes[a], 1, k), u.at(e.nodes[a], 2, k)};
    du1 = du1 + dNdx * ua;
    du2 = du2 + dNdy * ua;
  }
  const Vec3 t = (1.0 / 3.0) * (basis_traction(mesh, e, 0, k) + basis_traction(mesh, e, 1, k) +
                                basis_traction(mesh, e, 2, k));
  const double eps11 = dot(e1, du1), eps22 = dot(e2, du2), eps12 = 0.5 * (dot(e1, du2) + dot(e2, du1));
  const double s_nn = dot(t, n), s_1n = dot(t, e1), s_2n = dot(t, e2);
  const double plane = c.E / (1.0 - c.nu * c.nu), lateral = c.nu / (1.0 - c.nu);
  const double s11 = plane * (eps11 + c.nu * eps22) + lateral * s_nn;
  const double s22 = plane * (eps22 + c.nu * eps11) + lateral * s_nn;
  const double s12 = 2.0 * c.mu * eps12;
  // sigma = sum_ab L_ab f_a f_b with (f1, f2, f3) = (e1, e2, n).
  const Vec3 f[3] = {e1, e2, n};
  const double L[3][3] = {{s11, s12, s_1n}, {s12, s22, s_2n}, {s_1n, s_2n, s_nn}};
  Mat3 g{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) g[3 * i + j] += L[a][b] * component(f[a], i) * component(f[b], j);
  return sym_from_full(g);
}

bool share_edge(const Element& a, const Element& b) {
  int common = 0;
  for (auto i : a.nodes)
    for (auto j : b.nodes) common += i == j;
  return common >= 2;
}

// The incident elements of `node` in the largest smooth patch (normals
// within the feature angle across shared edges).
std::vector<std::uint32_t> smooth_patch(const BoundaryMesh& mesh, std::size_t node, double cos_feature) {
  const std::vector<std::uint32_t>& around = mesh.node_elements[node];
  std::vector<int> group(around.size(), -1);
  int groups = 0;
  for (std::size_t s = 0; s < around.size(); ++s) {
    if (group[s] >= 0) continue;
    group[s] = groups;
    std::vector<std::size_t> stack{s};
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < around.size(); ++b) {
        if (group[b] >= 0) continue;
        const Element& ea = mesh.elements[around[a]];
        const Element& eb = mesh.elements[around[b]];
        if (share_edge(ea, eb) && dot(ea.normal, eb.normal) >= cos_feature) {
          group[b] = groups;
          stack.push_back(b);
        }
      }
    }
    ++groups;
  }
  std::vector<double> area(groups, 0.0);
  for (std::size_t s = 0; s < around.size(); ++s) area[group[s]] += mesh.elements[around[s]].area;
  const int best = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
  std::vector<std::uint32_t> patch;
  for (std::size_t s = 0; s < around.size(); ++s)
    if (group[s] == best) patch.push_back(around[s]);
  return patch;
}

}  // namespace

WallBasis recover_wall_stress(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                              const BasisDisplacements& u, double feature_angle_deg) {
  WallBasis w;
  w.element.resize(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (int k = 0; k < kBasisCount; ++k) w.element[e][k] = element_stress(mesh, elastic, mesh.elements[e], u, k);
  const double cos_feature = std::cos(feature_angle_deg * 3.14159265358979323846 / 180.0);
  w.node.resize(mesh.nodes.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const std::vector<std::uint32_t> patch = smooth_patch(mesh, i, cos_feature);
    double total = 0;
    std::array<Sym, kBasisCount> sum{};
    for (std::uint32_t e : patch) {
      const double a = mesh.elements[e].area;
      total += a;
      for (int k = 0; k < kBasisCount; ++k)
        for (int s = 0; s < 6; ++s) sum[k][s] += a * w.element[e][k][s];
    }
    for (int k = 0; k < kBasisCount; ++k)
      for (int s = 0; s < 6; ++s) sum[k][s] /= total;
    w.node[i] = sum;
  }
  return w;
}

}  // namespace adit::bem
