#include "bem_solution.h"

#include "bem_solution_file.h"
#include "far_field_basis.h"
#include "fast_field.h"
#include "parallel.h"
#include <adit/viz/principal_stress.h>

#include <adit/error.h>

#include <sstream>

namespace adit::bem {

namespace {

Sym compression_positive(const Sym& tension_positive) {
  Sym s;
  for (int c = 0; c < 6; ++c) s[c] = -tension_positive[c];
  return s;
}

// Appends stress, principal values and directions of `stress` (compression
// positive) to the per-item fields, in the one convention of
// <adit/viz/principal_stress.h> (right-handed, sigma1 and sigma2 pointing
// down), the grids' too.
struct StressFields {
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  Field value[3] = {{"sigma1", FieldKind::Scalar, "MPa", {}},
                    {"sigma2", FieldKind::Scalar, "MPa", {}},
                    {"sigma3", FieldKind::Scalar, "MPa", {}}};
  Field direction[3] = {{"sigma1_direction", FieldKind::Vector, "", {}},
                        {"sigma2_direction", FieldKind::Vector, "", {}},
                        {"sigma3_direction", FieldKind::Vector, "", {}}};
  Field trend[3] = {{"sigma1_trend", FieldKind::Scalar, "deg", {}},
                    {"sigma2_trend", FieldKind::Scalar, "deg", {}},
                    {"sigma3_trend", FieldKind::Scalar, "deg", {}}};
  Field plunge[3] = {{"sigma1_plunge", FieldKind::Scalar, "deg", {}},
                     {"sigma2_plunge", FieldKind::Scalar, "deg", {}},
                     {"sigma3_plunge", FieldKind::Scalar, "deg", {}}};

  void add(const Sym& s) {
    stress.values.insert(stress.values.end(), s.begin(), s.end());
    const viz::PrincipalStresses p = viz::principal_stresses(s);
    for (int k = 0; k < 3; ++k) {
      value[k].values.push_back(p.values[k]);
      direction[k].values.insert(direction[k].values.end(), {p.axes[k].x, p.axes[k].y, p.axes[k].z});
      const viz::TrendPlunge line = viz::trend_plunge(p.axes[k]);
      trend[k].values.push_back(line.trend);
      plunge[k].values.push_back(line.plunge);
    }
  }
  void move_into(FieldSet& set) {
    set.set(std::move(stress));
    for (int k = 0; k < 3; ++k) set.set(std::move(value[k]));
    for (int k = 0; k < 3; ++k) set.set(std::move(direction[k]));
    for (int k = 0; k < 3; ++k) set.set(std::move(trend[k]));
    for (int k = 0; k < 3; ++k) set.set(std::move(plunge[k]));
  }
};

Sym combine(const std::array<Sym, kBasisCount>& basis, const BasisCoefficients& c) {
  Sym s{};
  for (int k = 0; k < kBasisCount; ++k)
    for (int q = 0; q < 6; ++q) s[q] += c[k] * basis[k][q];
  return s;
}

Sym add(const Sym& a, const Sym& b) {
  Sym s;
  for (int q = 0; q < 6; ++q) s[q] = a[q] + b[q];
  return s;
}

}  // namespace

BemSolution::BemSolution(SolutionData data, const FieldStress& field) : data_(std::move(data)) {
  set_field_stress(field);
}

void BemSolution::set_field_stress(const FieldStress& field) {
  const BoundaryMesh& mesh = data_.mesh;
  bool any_gradient = false;
  for (double g : field.gradient) any_gradient = any_gradient || g != 0;
  if (field.gravitational && any_gradient) {
    // Above the reference elevation the field is clipped to the constant
    // part, which the linear basis cannot represent on the wall.
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
      const double z = mesh.nodes[i].z + mesh.origin.z;
      if (z > field.reference_elevation + 1e-9 * (1.0 + std::fabs(z))) {
        std::ostringstream msg;
        msg << "gravitational far field: the reference elevation " << field.reference_elevation
            << " m is below the top of the excavations (a wall node is at z = " << z
            << " m); set it at or above the highest opening";
        throw Error(msg.str());
      }
    }
  }
  field_ = field;
  const BasisCoefficients c = basis_coefficients(field, mesh.origin.z);
  state_.displacement.assign(mesh.nodes.size(), Vec3{});
  state_.wall_stress.assign(mesh.nodes.size(), Sym{});
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    double u[3] = {0, 0, 0};
    for (int comp = 0; comp < 3; ++comp)
      for (int k = 0; k < kBasisCount; ++k) u[comp] += c[k] * data_.displacements.at(i, comp, k);
    state_.displacement[i] = {u[0], u[1], u[2]};
    state_.wall_stress[i] = combine(data_.wall.node[i], c);
  }
  state_.traction.assign(mesh.elements.size(), {});
  for (std::size_t ei = 0; ei < mesh.elements.size(); ++ei)
    for (int a = 0; a < 3; ++a) {
      Vec3 t;
      for (int k = 0; k < kBasisCount; ++k)
        if (c[k] != 0) t = t + c[k] * basis_traction(mesh, mesh.elements[ei], a, k);
      state_.traction[ei][a] = t;
    }
  prepare_far_field(mesh, state_);
}

void BemSolution::save(const std::string& path, Progress& progress) const {
  progress.check();
  write_solution_file(path, data_);
}

std::vector<TriangleSurface> BemSolution::wall_results() const {
  const BoundaryMesh& mesh = data_.mesh;
  const BasisCoefficients c = basis_coefficients(field_, mesh.origin.z);
  std::vector<TriangleSurface> out;
  for (std::size_t si = 0; si < data_.surfaces.size(); ++si) {
    const TriangleSurface& in = data_.surfaces[si];
    TriangleSurface s;
    s.name = in.name;
    s.layer = in.layer;
    s.vertices = in.vertices;
    s.triangles = in.triangles;
    const std::uint32_t node0 = mesh.surface_node_offset[si], elem0 = mesh.surface_element_offset[si];
    Field displacement{"displacement", FieldKind::Vector, "m", {}};
    StressFields nodal, cells;
    for (std::size_t v = 0; v < in.vertices.size(); ++v) {
      const std::size_t i = node0 + v;
      const Vec3 u = state_.displacement[i];
      displacement.values.insert(displacement.values.end(), {u.x, u.y, u.z});
      const Sym far = far_field_at(field_, in.vertices[v].z);
      nodal.add(compression_positive(add(far, state_.wall_stress[i])));
    }
    for (std::size_t t = 0; t < in.triangles.size(); ++t) {
      const Element& e = mesh.elements[elem0 + t];
      const Sym far = far_field_at(field_, e.centroid.z + mesh.origin.z);
      cells.add(compression_positive(add(far, combine(data_.wall.element[elem0 + t], c))));
    }
    s.point_fields.set(std::move(displacement));
    nodal.move_into(s.point_fields);
    cells.move_into(s.cell_fields);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<PointResult> BemSolution::evaluate(const std::vector<Vec3>& points, Progress& progress) const {
  std::vector<PointResult> results(points.size());
  if (points.empty()) return results;
  const BoundaryMesh& mesh = data_.mesh;
  auto store = [&](std::size_t p, const PointEvaluation& ev) {
    PointResult& r = results[p];
    r.inside = ev.inside;
    if (!ev.inside) {
      r.stress = compression_positive(add(far_field_at(field_, points[p].z), ev.stress));
      r.displacement = ev.displacement;
    }
  };
  // The clustered far field pays once the direct sums take more than a
  // fraction of a second (bench/bem: break-even near 1e7 point-element pairs).
  const FieldMethod method = data_.evaluation.method;
  if (method == FieldMethod::Fast ||
      (method == FieldMethod::Automatic && double(points.size()) * mesh.elements.size() >= 1e7)) {
    std::vector<Vec3> local(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) local[p] = points[p] - mesh.origin;
    FastFieldSettings settings;
    settings.tolerance = data_.evaluation.tolerance;
    settings.threads = data_.threads;
    const std::vector<PointEvaluation> evs =
        evaluate_points_fast(mesh, data_.elastic, state_, data_.evaluation, local, settings, progress);
    for (std::size_t p = 0; p < points.size(); ++p) store(p, evs[p]);
    return results;
  }
  parallel_chunks(points.size(), data_.threads, progress, "evaluating stresses in the rock",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t p = begin; p < end && !counter.stop; ++p) {
                      store(p, evaluate_point(mesh, data_.elastic, state_, data_.evaluation,
                                              points[p] - mesh.origin));
                      ++counter.done;
                    }
                  });
  return results;
}

}  // namespace adit::bem
