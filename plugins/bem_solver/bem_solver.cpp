#include "bem_solver.h"

#include "bem_solution.h"
#include "bem_system.h"
#include "linear_solvers.h"
#include "parallel.h"

#include <adit/error.h>

#include <chrono>

namespace adit::bem {

namespace {

double real_or(const ParamValues& p, const std::string& name, double fallback) {
  return p.has(name) ? p.real(name) : fallback;
}
long long integer_or(const ParamValues& p, const std::string& name, long long fallback) {
  return p.has(name) ? p.integer(name) : fallback;
}

SolveMethod parse_method(const ParamValues& p) {
  const std::string m = p.has("method") ? p.text("method") : "auto";
  if (m == "auto") return SolveMethod::Automatic;
  if (m == "lu") return SolveMethod::DenseLU;
  if (m == "gmres") return SolveMethod::Gmres;
  throw Error("parameter 'method' must be auto, lu or gmres, not '" + m + "'");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string BemSolver::description() const {
  return "Direct boundary-element method with planar three-node triangles (linear displacement, "
         "constant or linear traction), collocation at the nodes and Kelvin kernels.";
}

std::vector<ParamDesc> BemSolver::parameters() const {
  auto integer = [](std::string name, long long def, double lo, double hi, std::string help) {
    ParamDesc d;
    d.name = std::move(name);
    d.type = ParamType::Integer;
    d.default_value = def;
    d.min = lo;
    d.max = hi;
    d.help = std::move(help);
    return d;
  };
  auto real = [](std::string name, double def, double lo, double hi, std::string unit, std::string help) {
    ParamDesc d;
    d.name = std::move(name);
    d.type = ParamType::Real;
    d.default_value = def;
    d.min = lo;
    d.max = hi;
    d.unit = std::move(unit);
    d.help = std::move(help);
    return d;
  };
  ParamDesc method;
  method.name = "method";
  method.type = ParamType::Choice;
  method.default_value = std::string("auto");
  method.choices = {"auto", "lu", "gmres"};
  method.help = "Linear solver: dense LU, GMRES with block-Jacobi preconditioning, or chosen by model size.";
  return {
      integer("threads", 0, 0, 256, "Worker threads for assembly and evaluation (0: all cores)."),
      method,
      integer("lu_max_nodes", 1500, 0, 1e9, "With method auto: dense LU up to this many nodes, GMRES above."),
      real("tolerance", 1e-8, 1e-14, 1e-2, "", "GMRES: relative residual to reach."),
      integer("max_iterations", 1000, 1, 1e6, "GMRES: iterations at most."),
      integer("singular_points", 6, 2, 32, "Gauss points per direction of the Duffy map on singular elements."),
      real("near_field_ratio", 2.0, 0.5, 100, "",
           "Elements closer than this many element sizes are subdivided adaptively."),
      real("seven_point_ratio", 4.0, 0.5, 100, "", "Below this distance ratio the 7-point rule is used, above the 3-point rule."),
      real("one_point_ratio", 10.0, 0.5, 1000, "", "Beyond this distance ratio one quadrature point per element is used."),
      real("wall_blend_fraction", 0.5, 0.0, 5.0, "",
           "Points nearer the wall than this fraction of the element size blend wall and interior values."),
      real("feature_angle", 30.0, 0.0, 180.0, "deg", "Wall stresses are averaged to nodes across edges sharper than this."),
  };
}

std::unique_ptr<Solution> BemSolver::solve(const SolveProblem& problem, const ParamValues& params,
                                           Progress& progress) const {
  const Material& m = problem.material;
  if (!(m.E > 0)) throw Error("material: Young's modulus E must be positive (got " + std::to_string(m.E) + " MPa)");
  if (!(m.nu > -1.0 && m.nu < 0.5))
    throw Error("material: Poisson's ratio must lie in (-1, 0.5) (got " + std::to_string(m.nu) + ")");

  SolutionData data;
  data.threads = resolve_thread_count(integer_or(params, "threads", 0));
  data.elastic = ElasticConstants(m.E, m.nu);
  data.evaluation.quadrature = make_quadrature_settings(
      static_cast<int>(integer_or(params, "singular_points", 6)), real_or(params, "near_field_ratio", 2.0),
      real_or(params, "seven_point_ratio", 4.0), real_or(params, "one_point_ratio", 10.0));
  data.evaluation.blend_fraction = real_or(params, "wall_blend_fraction", 0.5);
  SolveOptions options;
  options.method = parse_method(params);
  options.lu_max_nodes = static_cast<std::size_t>(integer_or(params, "lu_max_nodes", 1500));
  options.tolerance = real_or(params, "tolerance", 1e-8);
  options.max_iterations = static_cast<int>(integer_or(params, "max_iterations", 1000));
  options.threads = data.threads;

  data.surfaces = problem.excavations;
  for (TriangleSurface& s : data.surfaces) s.point_fields = {}, s.cell_fields = {};
  data.mesh = build_boundary_mesh(problem.excavations);

  auto t0 = std::chrono::steady_clock::now();
  SolveReport report;
  {
    BemSystem system = assemble_system(data.mesh, data.elastic, data.evaluation.quadrature, data.threads, progress);
    data.stats.assembly_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Eigen::MatrixXd X = solve_system(system, options, progress, report);
    data.displacements.values.resize(X.size());
    for (Eigen::Index row = 0; row < X.rows(); ++row)
      for (Eigen::Index k = 0; k < X.cols(); ++k) data.displacements.values[row * kBasisCount + k] = X(row, k);
  }  // the matrix is freed here: superposition needs only the twelve responses
  progress.report(0.0, "recovering wall stresses");
  data.wall = recover_wall_stress(data.mesh, data.elastic, data.displacements, real_or(params, "feature_angle", 30.0));
  progress.report(1.0, "recovering wall stresses");
  data.stats.solve_seconds = seconds_since(t0);
  data.stats.nodes = data.mesh.nodes.size();
  data.stats.elements = data.mesh.elements.size();
  data.stats.iterations = report.iterations;
  data.stats.residual = report.residual;
  data.stats.method = report.method;
  return std::make_unique<BemSolution>(std::move(data), problem.field_stress);
}

}  // namespace adit::bem
