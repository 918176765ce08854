#include "field_evaluator.h"

#include "closest_point.h"

#include <limits>

namespace adit::bem {

namespace {

struct RawEvaluation {
  std::array<double, 6> stress{};
  Vec3 displacement;
  double winding = 0;
  double nearest_distance = std::numeric_limits<double>::infinity();
  std::size_t nearest_element = 0;
  std::array<double, 3> nearest_bary{};
};

RawEvaluation integrate_identity(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                                 const CurrentBoundaryState& state, const QuadratureSettings& quad, Vec3 x) {
  RawEvaluation out;
  const double four_pi = 4.0 * 3.14159265358979323846;
  for (std::size_t ei = 0; ei < mesh.elements.size(); ++ei) {
    const Element& e = mesh.elements[ei];
    const Vec3 p[3] = {mesh.nodes[e.nodes[0]], mesh.nodes[e.nodes[1]], mesh.nodes[e.nodes[2]]};
    const Vec3 u[3] = {state.displacement[e.nodes[0]], state.displacement[e.nodes[1]],
                       state.displacement[e.nodes[2]]};
    const std::array<Vec3, 3>& t = state.traction[ei];
    const double centroid_distance = norm(e.centroid - x);
    const bool near = centroid_distance < quad.near_ratio * e.size;
    if (centroid_distance < 1.5 * e.size + out.nearest_distance) {
      const std::array<double, 3> b = closest_point_bary(x, p[0], p[1], p[2]);
      const double d = norm(b[0] * p[0] + b[1] * p[1] + b[2] * p[2] - x);
      if (d < out.nearest_distance) {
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
  return out;
}

}  // namespace

PointEvaluation evaluate_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const CurrentBoundaryState& state, const EvaluationSettings& settings, Vec3 x) {
  const RawEvaluation raw = integrate_identity(mesh, elastic, state, settings.quadrature, x);
  PointEvaluation result;
  result.inside = raw.winding > 0.5;
  if (result.inside) return result;
  const Element& e = mesh.elements[raw.nearest_element];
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
