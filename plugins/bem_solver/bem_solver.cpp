#include "bem_solver.h"

#include "bem_solution.h"
#include "bem_system.h"
#include "linear_solvers.h"
#include "parallel.h"

#include <adit/error.h>
#include <adit/parameter_reading.h>

#include <chrono>

namespace adit::bem {

namespace {

SolveMethod parse_method(const std::string& m) {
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
  return {
      integer_param("threads", 0, 0, 256, "Worker threads for assembly and evaluation (0: all cores)."),
      choice_param("method", "auto", {"auto", "lu", "gmres"},
                   "Linear solver: dense LU, GMRES with block-Jacobi preconditioning, or chosen by model size."),
      integer_param("lu_max_nodes", 1500, 0, 1e9, "With method auto: dense LU up to this many nodes, GMRES above."),
      real_param("tolerance", 1e-8, "", "GMRES: relative residual to reach.", 1e-14, 1e-2),
      integer_param("max_iterations", 1000, 1, 1e6, "GMRES: iterations at most."),
      integer_param("singular_points", 6, 2, 32, "Gauss points per direction of the Duffy map on singular elements."),
      real_param("near_field_ratio", 2.0, "", "Elements closer than this many element sizes are subdivided adaptively.",
                 0.5, 100),
      real_param("seven_point_ratio", 4.0, "",
                 "Below this distance ratio the 7-point rule is used, above the 3-point rule.", 0.5, 100),
      real_param("one_point_ratio", 10.0, "", "Beyond this distance ratio one quadrature point per element is used.",
                 0.5, 1000),
      real_param("wall_blend_fraction", 0.5, "",
                 "Points nearer the wall than this fraction of the element size blend wall and interior values.", 0.0,
                 5.0),
      real_param("feature_angle", 30.0, "deg", "Wall stresses are averaged to nodes across edges sharper than this.",
                 0.0, 180.0),
  };
}

std::unique_ptr<Solution> BemSolver::solve(const SolveProblem& problem, const ParamValues& params,
                                           Progress& progress) const {
  const Material& m = problem.material;
  if (!(m.E > 0)) throw Error("material: Young's modulus E must be positive (got " + std::to_string(m.E) + " MPa)");
  if (!(m.nu > -1.0 && m.nu < 0.5))
    throw Error("material: Poisson's ratio must lie in (-1, 0.5) (got " + std::to_string(m.nu) + ")");

  const ParameterReader p(*this, params);
  SolutionData data;
  data.threads = resolve_thread_count(p.integer("threads"));
  data.elastic = ElasticConstants(m.E, m.nu);
  data.evaluation.quadrature = make_quadrature_settings(
      static_cast<int>(p.integer("singular_points")), p.real("near_field_ratio"), p.real("seven_point_ratio"),
      p.real("one_point_ratio"));
  data.evaluation.blend_fraction = p.real("wall_blend_fraction");
  SolveOptions options;
  options.method = parse_method(p.choice("method"));
  options.lu_max_nodes = static_cast<std::size_t>(p.integer("lu_max_nodes"));
  options.tolerance = p.real("tolerance");
  options.max_iterations = static_cast<int>(p.integer("max_iterations"));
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
  data.wall = recover_wall_stress(data.mesh, data.elastic, data.displacements, p.real("feature_angle"));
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
