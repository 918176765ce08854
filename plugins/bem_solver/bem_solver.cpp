#include "bem_solver.h"

#include <adit/machine_memory.h>
#include "bem_solution.h"
#include "bem_solution_file.h"
#include "bem_system.h"
#include "compressed_system.h"
#include "linear_solvers.h"
#include "parallel.h"

#include <adit/error.h>
#include <adit/parameter_reading.h>

#include <chrono>
#include <optional>

namespace adit::bem {

namespace {

// The dense solver for methods dense, lu and gmres (auto: by size).
SolveMethod dense_method(const std::string& m) {
  if (m == "lu") return SolveMethod::DenseLU;
  if (m == "gmres") return SolveMethod::Gmres;
  return SolveMethod::Automatic;
}

bool uses_lu(const SolveOptions& o, std::size_t nodes) {
  return o.method == SolveMethod::DenseLU ||
         (o.method == SolveMethod::Automatic && nodes <= o.lu_max_nodes);
}

[[noreturn]] void refuse(const std::string& what, std::size_t nodes, double need, double limit,
                         const std::string& advice) {
  throw NotEnoughMemory(
      "the " + what + " needs about " + format_bytes(need) + " for " + std::to_string(nodes) +
      " nodes, more than the " + format_bytes(limit) +
      " allowed (parameter memory_limit, 0: 90% of the available memory): " + advice);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// auto: the compressed solver's time follows the numbers its matrix
// holds, 1.4 to 1.9 times the dense solver's CPU per number
// (bench_bem_compressed, README: spheres of 2,562 and 4,842 nodes and a
// 4,104-node block of stopes), so it is faster below 53 to 71% of the
// dense matrix's 9 N^2 numbers; 50% estimated (the estimate is 5-16% above
// what is stored) leaves the break-even to the dense solve.
bool compressed_is_faster(const CompressedPlan& plan, std::size_t nodes) {
  const double dense_entries = 9.0 * double(nodes) * double(nodes);
  return plan.matrix_entries <= 0.5 * dense_entries;
}

void store_displacements(const Eigen::MatrixXd& X, BasisDisplacements& out) {
  out.values.resize(X.size());
  for (Eigen::Index row = 0; row < X.rows(); ++row)
    for (Eigen::Index k = 0; k < X.cols(); ++k) out.values[row * kBasisCount + k] = X(row, k);
}

}  // namespace

std::string BemSolver::description() const {
  return "Direct boundary-element method with planar three-node triangles (linear displacement, "
         "constant or linear traction), collocation at the nodes and Kelvin kernels.";
}

std::vector<ParamDesc> BemSolver::parameters() const {
  return {
      integer_param("threads", 0, 0, 256,
                    "Worker threads for assembly and evaluation (0: all cores)."),
      choice_param("method", "auto", {"auto", "dense", "compressed", "lu", "gmres"},
                   "dense: the full matrix, by LU or GMRES (lu, gmres to force one); "
                   "compressed: a hierarchical matrix (ACA) with GMRES, for large models; "
                   "auto: compressed from compressed_min_nodes on where it is faster, "
                   "or when the dense matrix would not fit in memory."),
      integer_param("lu_max_nodes", 1500, 0, 1e9,
                    "Dense solver: LU up to this many nodes, GMRES above."),
      integer_param("compressed_min_nodes", 3000, 0, 1e9,
                    "With method auto: from this many nodes, the compressed solver when its "
                    "estimated matrix holds below 50% of the dense one's numbers, "
                    "where it is faster (below 3,000 nodes dense is faster)."),
      real_param("tolerance", 1e-5, "",
                 "Relative accuracy of the linear algebra: GMRES residual, and for the "
                 "compressed solver also its low-rank blocks (from 4e-6 up, its blocks are "
                 "stored in single precision, all but the diagonal ones: half the memory, "
                 "rounding 2^-24 of each number).",
                 1e-14, 1e-2),
      real_param("memory_limit", 0.0, "GB",
                 "Memory a solve may use (0: 90% of the memory available at the start).", 0.0, 1e6),
      integer_param("max_iterations", 1000, 1, 1e6, "GMRES: iterations at most."),
      integer_param("singular_points", 6, 2, 32,
                    "Gauss points per direction of the Duffy map on singular elements."),
      real_param("near_field_ratio", 2.0, "",
                 "Elements closer than this many element sizes are subdivided adaptively.", 0.5,
                 100),
      real_param("seven_point_ratio", 4.0, "",
                 "Below this distance ratio the 7-point rule is used, above the 3-point rule.", 0.5,
                 100),
      real_param("one_point_ratio", 10.0, "",
                 "Beyond this distance ratio one quadrature point per element is used.", 0.5, 1000),
      real_param("wall_blend_fraction", 0.5, "",
                 "Points nearer the wall than this fraction of the element size "
                 "blend wall and interior values.",
                 0.0, 5.0),
      choice_param("field_evaluation", "auto", {"auto", "direct", "fast"},
                   "Stresses at points: direct sums over all elements, or fast (clustered "
                   "far field by Chebyshev interpolation at the tolerance, direct near the "
                   "walls); auto: fast from 1e7 "
                   "point-element pairs."),
      real_param("feature_angle", 30.0, "deg",
                 "Wall stresses are averaged to nodes across edges sharper than this.", 0.0, 180.0),
  };
}

std::unique_ptr<Solution> BemSolver::solve(const SolveProblem& problem, const ParamValues& params,
                                           Progress& progress) const {
  const Material& m = problem.material;
  if (!(m.E > 0))
    throw Error("material: Young's modulus E must be positive (got " + std::to_string(m.E) +
                " MPa)");
  if (!(m.nu > -1.0 && m.nu < 0.5))
    throw Error("material: Poisson's ratio must lie in (-1, 0.5) (got " + std::to_string(m.nu) +
                ")");

  const ParameterReader p(*this, params);
  SolutionData data;
  data.threads = resolve_thread_count(p.integer("threads"));
  data.elastic = ElasticConstants(m.E, m.nu);
  data.evaluation.quadrature = make_quadrature_settings(
      static_cast<int>(p.integer("singular_points")), p.real("near_field_ratio"),
      p.real("seven_point_ratio"), p.real("one_point_ratio"));
  data.evaluation.blend_fraction = p.real("wall_blend_fraction");
  const std::string field_method = p.choice("field_evaluation");
  data.evaluation.method = field_method == "fast"     ? FieldMethod::Fast
                           : field_method == "direct" ? FieldMethod::Direct
                                                      : FieldMethod::Automatic;
  data.evaluation.tolerance = p.real("tolerance");
  const std::string method = p.choice("method");
  SolveOptions options;
  options.method = dense_method(method);
  options.lu_max_nodes = static_cast<std::size_t>(p.integer("lu_max_nodes"));
  options.tolerance = p.real("tolerance");
  options.max_iterations = static_cast<int>(p.integer("max_iterations"));
  options.threads = data.threads;
  const double memory_limit = p.real("memory_limit") > 0 ? 1e9 * p.real("memory_limit")
                                                         : 0.9 * double(available_memory_bytes());

  data.surfaces = problem.excavations;
  for (TriangleSurface& s : data.surfaces) s.point_fields = {}, s.cell_fields = {};
  data.mesh = build_boundary_mesh(problem.excavations);

  // Decide with the memory estimates, before anything large is allocated.
  const std::size_t nodes = data.mesh.nodes.size();
  const double dense_bytes = dense_solver_bytes(nodes, uses_lu(options, nodes), options.restart);
  const bool fits_dense = memory_limit <= 0 || dense_bytes <= memory_limit;
  CompressedOptions co;
  co.tolerance = options.tolerance;
  co.threads = data.threads;
  co.max_iterations = options.max_iterations;
  std::optional<CompressedPlan> compressed_plan;  // cheap next to the solve: trees and a sample
  const bool consider_compressed =
      method == "compressed" ||
      (method == "auto" &&
       (nodes >= static_cast<std::size_t>(p.integer("compressed_min_nodes")) || !fits_dense));
  if (consider_compressed)
    compressed_plan = plan_compressed(data.mesh, data.elastic, data.evaluation.quadrature, co);
  const bool compressed = consider_compressed && (method == "compressed" || !fits_dense ||
                                                  compressed_is_faster(*compressed_plan, nodes));
  SolveReport report;
  double linear_solve_seconds = 0;
  if (compressed) {
    const CompressedPlan& plan = *compressed_plan;
    if (memory_limit > 0 && plan.estimated_bytes > memory_limit)
      refuse("compressed solver", nodes, plan.estimated_bytes, memory_limit,
             "raise the tolerance (now " + std::to_string(options.tolerance) +
                 "), coarsen the mesh, or run on a machine with more memory");
    const Eigen::MatrixXd X =
        solve_compressed(plan, data.mesh, data.elastic, data.evaluation.quadrature, co, progress,
                         report, data.compressed);
    data.compressed.estimated_bytes = plan.estimated_bytes;
    data.compressed.estimated_matrix_bytes = plan.matrix_bytes;
    data.stats.assembly_seconds = data.compressed.assembly_seconds;
    linear_solve_seconds = data.compressed.solve_seconds;
    store_displacements(X, data.displacements);
  } else {
    if (!fits_dense)
      refuse(uses_lu(options, nodes) ? "dense LU solver" : "dense GMRES solver", nodes, dense_bytes,
             memory_limit, "use method compressed (or auto)");
    auto t0 = std::chrono::steady_clock::now();
    BemSystem system = assemble_system(data.mesh, data.elastic, data.evaluation.quadrature,
                                       data.threads, progress);
    data.stats.assembly_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    store_displacements(solve_system(system, options, progress, report), data.displacements);
    linear_solve_seconds = seconds_since(t0);
  }  // the matrix is freed here: superposition needs only the twelve responses
  const auto t_wall = std::chrono::steady_clock::now();
  progress.report(0.0, "recovering wall stresses");
  data.wall =
      recover_wall_stress(data.mesh, data.elastic, data.displacements, p.real("feature_angle"));
  progress.report(1.0, "recovering wall stresses");
  data.stats.solve_seconds = linear_solve_seconds + seconds_since(t_wall);
  data.stats.nodes = data.mesh.nodes.size();
  data.stats.elements = data.mesh.elements.size();
  data.stats.iterations = report.iterations;
  data.stats.residual = report.residual;
  data.stats.method = report.method;
  return std::make_unique<BemSolution>(std::move(data), problem.field_stress);
}

std::unique_ptr<Solution> BemSolver::restore(const std::string& path, const FieldStress& field,
                                             const ParamValues& params, Progress& progress) const {
  const ParameterReader p(*this, params);
  progress.report(0.0, "reading the kept solution");
  SolutionData data = read_solution_file(path);
  data.threads = resolve_thread_count(p.integer("threads"));
  progress.report(1.0, "reading the kept solution");
  return std::make_unique<BemSolution>(std::move(data), field);
}

}  // namespace adit::bem
