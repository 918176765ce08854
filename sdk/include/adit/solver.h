// Stress solvers: given the openings, the rock and the far-field stress,
// produce a Solution that gives wall results and stresses anywhere.
// All stresses at this interface are compression positive, in MPa.
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/progress.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace adit {

// xx, yy, zz, xy, yz, zx.
using StressTensor = std::array<double, 6>;

struct Material {
  double E = 50000.0;  // Young's modulus, MPa
  double nu = 0.25;    // Poisson's ratio
};

// sigma(z) = stress + max(0, reference_elevation - z) * gradient when
// gravitational, else stress everywhere.
struct FieldStress {
  StressTensor stress{0, 0, 0, 0, 0, 0};
  bool gravitational = false;
  double reference_elevation = 0.0;      // m
  StressTensor gradient{0, 0, 0, 0, 0, 0};  // MPa per m of depth
};

struct SolveProblem {
  std::vector<TriangleSurface> excavations;  // closed, checked meshes
  Material material;
  FieldStress field_stress;
};

struct PointResult {
  StressTensor stress{0, 0, 0, 0, 0, 0};
  Vec3 displacement;
  bool inside = false;  // inside an opening: stress and displacement unset
};

struct SolveStats {
  std::size_t nodes = 0, elements = 0;
  int iterations = 0;
  double residual = 0.0;
  double assembly_seconds = 0.0, solve_seconds = 0.0;
  std::string method;  // "dense LU", "GMRES + block Jacobi"
};

class ADIT_SDK_API Solution {
 public:
  virtual ~Solution() = default;
  // Superposition: new far field without a new solve.
  virtual void set_field_stress(const FieldStress& field) = 0;
  // The excavation surfaces with point and cell fields: "displacement",
  // "stress", "sigma1", "sigma2", "sigma3", ...
  virtual std::vector<TriangleSurface> wall_results() const = 0;
  virtual std::vector<PointResult> evaluate(const std::vector<Vec3>& points,
                                            Progress& progress) const = 0;
  virtual SolveStats stats() const = 0;
};

class ADIT_SDK_API Solver : public Component {
 public:
  virtual std::unique_ptr<Solution> solve(const SolveProblem& problem, const ParamValues& params,
                                          Progress& progress) const = 0;
};

}  // namespace adit
