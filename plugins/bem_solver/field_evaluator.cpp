#include "field_evaluator.h"

#include "closest_point.h"

#include <limits>

namespace adit::bem {

namespace {

}  // namespace

// The one-point rule of an element beyond the far ratio, written out so
// the loop over the (many) far elements stays short.
void add_far(const ElasticConstants& c, const FarElement& f, Vec3 x, RawEvaluation& out) {
  const Vec3 r = f.centroid - x;
  const double r2 = dot(r, r), inv_r = 1.0 / std::sqrt(r2);
  const Vec3 d = inv_r * r;
  const Vec3 t = f.area_traction, u = f.area_displacement, n = f.normal;
  const double nu = c.nu, b = 1.0 - 2.0 * nu;
  const double dt = dot(d, t), du = dot(d, u), nu_dot = dot(n, u), q = dot(d, n);
  // Displacement: U.t - T.u.
  const double fu = c.cu * inv_r, ft = c.ct * inv_r * inv_r;
  out.displacement = out.displacement + fu * ((3.0 - 4.0 * nu) * t + dt * d) -
                     ft * (q * (b * u + (3.0 * du) * d) - b * (nu_dot * d - du * n));
  // Stress: D.t - S.u (see kelvin_kernels.h).
  const double fd = c.cd * inv_r * inv_r, fs = c.cs * inv_r * inv_r * inv_r;
  const double D[3] = {d.x, d.y, d.z}, N[3] = {n.x, n.y, n.z}, T[3] = {t.x, t.y, t.z}, U[3] = {u.x, u.y, u.z};
  static const int I[6] = {0, 1, 2, 0, 1, 2}, J[6] = {0, 1, 2, 1, 2, 0};
  for (int s = 0; s < 6; ++s) {
    const int i = I[s], j = J[s];
    const double delta = i == j ? 1.0 : 0.0, dd = D[i] * D[j];
    const double single = b * (T[i] * D[j] + T[j] * D[i] - delta * dt) + 3.0 * dd * dt;
    const double dbl = 3.0 * q * (b * delta * du + nu * (U[i] * D[j] + U[j] * D[i]) - 5.0 * dd * du) +
                       3.0 * nu * (N[i] * D[j] + N[j] * D[i]) * du + b * (3.0 * nu_dot * dd + N[j] * U[i] + N[i] * U[j]) -
                       (1.0 - 4.0 * nu) * nu_dot * delta;
    out.stress[s] += fd * single - fs * dbl;
  }
  out.winding -= f.area * q * inv_r * inv_r / (4.0 * 3.14159265358979323846);
}

void add_element(const BoundaryMesh& mesh, const ElasticConstants& elastic, const CurrentBoundaryState& state,
                 const QuadratureSettings& quad, Vec3 x, std::size_t ei, RawEvaluation& out) {
  const double four_pi = 4.0 * 3.14159265358979323846;
  const double far2 = quad.far_ratio * quad.far_ratio;
  const FarElement& f = state.far[ei];
  const Vec3 rc = f.centroid - x;
  const double rc2 = dot(rc, rc);
  if (rc2 >= far2 * f.size_squared) {
    add_far(elastic, f, x, out);
    return;
  }
  const Element& e = mesh.elements[ei];
  const Vec3 p[3] = {mesh.nodes[e.nodes[0]], mesh.nodes[e.nodes[1]], mesh.nodes[e.nodes[2]]};
  const Vec3 u[3] = {state.displacement[e.nodes[0]], state.displacement[e.nodes[1]],
                     state.displacement[e.nodes[2]]};
  const std::array<Vec3, 3>& t = state.traction[ei];
  const double centroid_distance = std::sqrt(rc2);
  const bool near = centroid_distance < quad.near_ratio * e.size;
  if (centroid_distance < 1.5 * e.size + out.nearest_distance) {
    const std::array<double, 3> b = closest_point_bary(x, p[0], p[1], p[2]);
    const double d = norm(b[0] * p[0] + b[1] * p[1] + b[2] * p[2] - x);
    // Ties (a point nearest to a shared edge or vertex) go to the lower
    // element index, so the near-wall blend does not depend on the order
    // the elements are visited in.
    const double tie = 1e-12 * (d + e.size);
    if (d < out.nearest_distance - tie || (d <= out.nearest_distance + tie && ei < out.nearest_element)) {
      out.nearest_distance = d;
      out.nearest_element = ei;
      out.nearest_bary = b;
    }
  }
  // Solid angle: exact near the element, from the quadrature further out.
  if (near) out.winding += solid_angle(x, p[0], p[1], p[2]) / four_pi;
  integrate_element(quad, x, p, e.area, e.size, [&](const Bary& N, Vec3 y, double w) {
    const Vec3 r = y - x;
    const Vec3 tq = N[0] * t[0] + N[1] * t[1] + N[2] * t[2];
    const Vec3 uq = N[0] * u[0] + N[1] * u[1] + N[2] * u[2];
    somigliana_stress(elastic, r, e.normal, tq, uq, w, out.stress);
    somigliana_displacement(elastic, r, e.normal, tq, uq, w, out.displacement);
    if (!near) {
      const double r2 = dot(r, r);
      out.winding -= w * dot(r, e.normal) / (r2 * std::sqrt(r2) * four_pi);
    }
  });
}

namespace {

RawEvaluation integrate_identity(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                                 const CurrentBoundaryState& state, const QuadratureSettings& quad, Vec3 x) {
  RawEvaluation out;
  for (std::size_t ei = 0; ei < mesh.elements.size(); ++ei) add_element(mesh, elastic, state, quad, x, ei, out);
  return out;
}

}  // namespace

void prepare_far_field(const BoundaryMesh& mesh, CurrentBoundaryState& state) {
  state.far.resize(mesh.elements.size());
  for (std::size_t ei = 0; ei < mesh.elements.size(); ++ei) {
    const Element& e = mesh.elements[ei];
    FarElement& f = state.far[ei];
    f.centroid = e.centroid;
    f.normal = e.normal;
    f.area = e.area;
    f.size_squared = e.size * e.size;
    const std::array<Vec3, 3>& t = state.traction[ei];
    const Vec3 u_mean = (1.0 / 3.0) * (state.displacement[e.nodes[0]] + state.displacement[e.nodes[1]] +
                                       state.displacement[e.nodes[2]]);
    f.area_traction = (e.area / 3.0) * (t[0] + t[1] + t[2]);
    f.area_displacement = e.area * u_mean;
  }
}

PointEvaluation evaluate_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const CurrentBoundaryState& state, const EvaluationSettings& settings, Vec3 x) {
  return finish_point(mesh, elastic, state, settings, integrate_identity(mesh, elastic, state, settings.quadrature, x));
}

PointEvaluation finish_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                             const CurrentBoundaryState& state, const EvaluationSettings& settings,
                             const RawEvaluation& raw) {
  PointEvaluation result;
  const Element& e = mesh.elements[raw.nearest_element];
  // A point on the wall itself (to rounding) is rock and gets the wall's own
  // values: its winding number is 1/2 but for the sign of a rounding error,
  // which would classify such points one way or the other at random.
  const bool on_wall = raw.nearest_distance <= 1e-9 * e.size;
  result.inside = !on_wall && raw.winding > 0.5;
  if (result.inside) return result;
  const double blend_distance = settings.blend_fraction * e.size;
  if (raw.nearest_distance >= blend_distance) {
    result.stress = raw.stress;
    result.displacement = raw.displacement;
    return result;
  }
  // Near the wall: blend the wall value with the identity one blend distance out.
  const std::array<double, 3>& b = raw.nearest_bary;
  const Vec3 wall_point = b[0] * mesh.nodes[e.nodes[0]] + b[1] * mesh.nodes[e.nodes[1]] + b[2] * mesh.nodes[e.nodes[2]];
  const Vec3 outward = -1.0 * e.normal;  // into the rock
  const RawEvaluation off =
      integrate_identity(mesh, elastic, state, settings.quadrature, wall_point + blend_distance * outward);
  const double s = raw.nearest_distance / blend_distance;
  for (int c = 0; c < 6; ++c) {
    double wall = 0;
    for (int a = 0; a < 3; ++a) wall += b[a] * state.wall_stress[e.nodes[a]][c];
    result.stress[c] = (1 - s) * wall + s * off.stress[c];
  }
  Vec3 wall_u;
  for (int a = 0; a < 3; ++a) wall_u = wall_u + b[a] * state.displacement[e.nodes[a]];
  result.displacement = (1 - s) * wall_u + s * off.displacement;
  return result;
}

}  // namespace adit::bem
