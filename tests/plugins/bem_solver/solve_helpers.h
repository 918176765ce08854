// Shared steps of the solver tests: run the solver on surfaces, read wall
// fields back, and measure errors against a reference field.
#pragma once

#include "analytic_solutions.h"

#include <adit/solver.h>

#include <functional>
#include <memory>
#include <string>

namespace adit::bem::test {

std::unique_ptr<Solution> run_solver(const std::vector<TriangleSurface>& surfaces, const FieldStress& field,
                                     Material material, ParamValues params = {});

// Compression-positive far field from a tension-positive tensor.
FieldStress constant_field_from_tension(const Sym& tension);

struct ErrorSummary {
  double max_stress = 0;        // max |component error| / scale
  double rms_stress = 0;
  double max_displacement = 0;  // max |u error| / max |u exact|
};

// Compares nodal wall results (point fields) with `exact` (tension positive total stress).
ErrorSummary wall_error(const Solution& solution, const std::function<ElasticField(Vec3)>& exact, double scale);

// Compares evaluate() at `points` with `exact`.
ErrorSummary interior_error(const Solution& solution, const std::vector<Vec3>& points,
                            const std::function<ElasticField(Vec3)>& exact, double scale);

// Points on spherical shells of radius R (several directions, not aligned with the mesh).
std::vector<Vec3> shell_points(double R, int count, Vec3 centre = {});

}  // namespace adit::bem::test
