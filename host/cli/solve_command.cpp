// `adit solve MODEL --out DIR [--set key=value]... [--plugin ID] [--threads N]`:
// runs the stress analysis of a model and writes walls.vtu, one .vti per
// grid and summary.json. Also the model-to-solution pipeline that
// `adit probe` (probe_command.cpp) shares.
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/io/vtk_writer.h"
#include "core/model/field_stress.h"
#include "core/model/grid_lattice.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"
#include "core/scalars/principal_stress.h"

#include <adit/importer.h>
#include <adit/mesher.h>
#include <adit/solver.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>

namespace adit::cli {

// Shared with probe_command.cpp: what a command needs to run a model.
struct SolveRequest {
  std::string model_path;
  std::vector<std::string> overrides;  // --set key=value
  std::optional<std::string> plugin;   // --plugin ID (solver component)
  std::optional<std::string> threads;  // --threads N
};
using SolvedModelUse = std::function<void(const core::Model&, const Solution&, Progress&)>;
void with_solved_model(const SolveRequest& request, const SolvedModelUse& use);
// Runs `body`, turning model and solver errors into exit codes: 1 for an
// invalid model or a model the solver cannot analyse, 2 for one that cannot
// be read. Usage errors and Cancelled pass through to main().
int exit_code_of(const std::string& command, const std::function<int()>& body);

int exit_code_of(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const core::InvalidModel& e) {
    for (const std::string& line : e.errors()) std::cerr << "adit " << command << ": " << line << "\n";
    return kExitInvalidInput;
  } catch (const core::UnreadableModel& e) {
    std::cerr << "adit " << command << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    std::cerr << "adit " << command << ": " << e.what() << "\n";
    return kExitInvalidInput;
  }
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Joins the parts of one opening, merging vertices at identical positions
// (parts of a recipe share their boundary polylines exactly).
TriangleSurface weld(const std::string& name, const std::vector<TriangleSurface>& parts) {
  TriangleSurface out;
  out.name = name;
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  for (const TriangleSurface& part : parts) {
    std::vector<std::uint32_t> map(part.vertices.size());
    for (std::size_t v = 0; v < part.vertices.size(); ++v) {
      const Vec3 p = part.vertices[v];
      auto [it, added] = index.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(out.vertices.size()));
      if (added) out.vertices.push_back(p);
      map[v] = it->second;
    }
    for (const Triangle& t : part.triangles) out.triangles.push_back({map.at(t[0]), map.at(t[1]), map.at(t[2])});
  }
  return out;
}

std::vector<Polyline> recipe_inputs(const core::Model& model, const core::RecipePart& part, const std::string& where) {
  std::vector<Polyline> inputs;
  for (const core::PartInput& input : part.inputs) {
    if (input.polyline) {
      inputs.push_back(*input.polyline);
      continue;
    }
    bool found = false;
    for (const core::PolylineSetSpec& set : model.polyline_sets)
      if (set.name == input.polyline_set) {
        inputs.insert(inputs.end(), set.polylines.begin(), set.polylines.end());
        found = true;
      }
    if (!found) throw Error(where + ": no polyline set named '" + input.polyline_set + "'");
  }
  return inputs;
}

std::vector<TriangleSurface> excavation_surfaces(const core::Model& model, const core::PluginRegistry& registry,
                                                 Progress& progress) {
  std::vector<TriangleSurface> surfaces;
  for (std::size_t e = 0; e < model.excavations.size(); ++e) {
    const core::ExcavationSpec& spec = model.excavations[e];
    const std::string where = "excavations[" + std::to_string(e) + "] ('" + spec.name + "')";
    std::vector<TriangleSurface> parts;
    if (!spec.surface.empty()) {
      const std::string id = spec.importer.empty() ? registry.importer_for_file(spec.surface).id : spec.importer;
      const std::shared_ptr<Importer> importer = registry.create<Importer>(id);
      const ImportedData data = core::call_plugin(id, [&] { return importer->read(spec.surface, {}, progress); });
      parts = data.surfaces;
      if (parts.empty()) throw Error(where + ": " + spec.surface + " holds no triangle surface");
    } else {
      for (std::size_t p = 0; p < spec.recipe.size(); ++p) {
        const core::RecipePart& part = spec.recipe[p];
        const std::shared_ptr<Mesher> mesher = registry.create<Mesher>(part.plugin);
        const std::vector<Polyline> inputs = recipe_inputs(model, part, where + ".recipe[" + std::to_string(p) + "]");
        parts.push_back(core::call_plugin(part.plugin, [&] { return mesher->mesh(inputs, part.parameters, progress); }));
      }
    }
    if (parts.empty()) throw Error(where + ": neither a surface file nor a recipe");
    surfaces.push_back(weld(spec.name, parts));
  }
  if (surfaces.empty()) throw Error("the model has no excavations to analyse");
  return surfaces;
}

}  // namespace

void with_solved_model(const SolveRequest& request, const SolvedModelUse& use) {
  core::LoadOptions options;
  options.overrides = request.overrides;
  const core::Model model = core::load_model(request.model_path, options);
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const std::string solver_id =
      request.plugin ? *request.plugin : (model.analysis.solver.empty() ? std::string("bem-solver") : model.analysis.solver);
  const std::shared_ptr<Solver> solver = registry.create<Solver>(solver_id);
  ParamValues params = model.analysis.parameters;
  if (request.threads) {
    std::vector<ParamDesc> descs = core::call_plugin(solver_id, [&] { return solver->parameters(); });
    core::apply_assignment(descs, params, "threads=" + *request.threads);
  }
  TerminalProgress progress;
  SolveProblem problem;
  problem.excavations = excavation_surfaces(model, registry, progress);
  problem.material = {model.material.E, model.material.nu};
  problem.field_stress = core::to_field_stress(model.field_stress, model.axes);
  std::unique_ptr<Solution> solution =
      core::call_plugin(solver_id, [&] { return solver->solve(problem, params, progress); });
  try {
    core::call_plugin(solver_id, [&] { use(model, *solution, progress); });
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
}

namespace {

// Grid fields from point results (compression positive): zero where masked.
void fill_grid(Grid3D& grid, const std::vector<PointResult>& results) {
  const std::size_t n = grid.point_count();
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * n, 0.0)};
  Field disp{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * n, 0.0)};
  Field s[3] = {{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma2", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma3", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)}};
  Field dir[3] = {{"sigma1_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma2_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma3_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)}};
  grid.mask.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const PointResult& r = results[i];
    if (r.inside) {
      grid.mask[i] = 1;
      continue;
    }
    std::copy(r.stress.begin(), r.stress.end(), stress.values.begin() + 6 * i);
    disp.values[3 * i] = r.displacement.x;
    disp.values[3 * i + 1] = r.displacement.y;
    disp.values[3 * i + 2] = r.displacement.z;
    const core::PrincipalStresses p = core::principal_stresses(r.stress);
    for (int k = 0; k < 3; ++k) {
      s[k].values[i] = p.values[k];
      dir[k].values[3 * i] = p.axes[k].x;
      dir[k].values[3 * i + 1] = p.axes[k].y;
      dir[k].values[3 * i + 2] = p.axes[k].z;
    }
  }
  grid.fields.set(std::move(stress));
  grid.fields.set(std::move(disp));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(s[k]));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(dir[k]));
}

std::string safe_file_name(const std::string& name, std::size_t index) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "grid" + std::to_string(index + 1) : out;
}

int run_solve(const std::vector<std::string>& args) {
  Arguments arguments(args, {}, {"--out", "-o", "--plugin", "--threads"}, {"--set"});
  SolveRequest request;
  request.model_path = arguments.required_positional(0, "MODEL");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::optional<std::string> out_dir = arguments.option("--out");
  if (!out_dir) out_dir = arguments.option("-o");
  if (!out_dir) throw UsageError("missing --out DIR");
  request.overrides = arguments.repeated("--set");
  request.plugin = arguments.option("--plugin");
  request.threads = arguments.option("--threads");

  const auto t_start = std::chrono::steady_clock::now();
  return exit_code_of("solve", [&] {
  with_solved_model(request, [&](const core::Model& model, const Solution& solution, Progress& progress) {
    const std::vector<TriangleSurface> walls = solution.wall_results();
    std::vector<Grid3D> grids;
    const auto t_grid = std::chrono::steady_clock::now();
    for (const core::GridSpec& spec : model.grids) {
      Grid3D grid = core::make_grid(spec);
      std::vector<Vec3> points;
      points.reserve(grid.point_count());
      for (int k = 0; k < grid.dims[2]; ++k)
        for (int j = 0; j < grid.dims[1]; ++j)
          for (int i = 0; i < grid.dims[0]; ++i) points.push_back(grid.point(i, j, k));
      fill_grid(grid, solution.evaluate(points, progress));
      grids.push_back(std::move(grid));
    }
    const double grid_seconds = seconds_since(t_grid);
    // Everything is computed: only now touch the output folder.
    std::filesystem::create_directories(*out_dir);
    const std::filesystem::path dir(*out_dir);
    nlohmann::json files = nlohmann::json::array();
    core::write_vtu((dir / "walls.vtu").string(), walls);
    files.push_back("walls.vtu");
    for (std::size_t g = 0; g < grids.size(); ++g) {
      const std::string leaf = safe_file_name(grids[g].name, g) + ".vti";
      core::write_vti((dir / leaf).string(), grids[g]);
      files.push_back(leaf);
    }
    const SolveStats st = solution.stats();
    std::size_t grid_points = 0;
    for (const Grid3D& g : grids) grid_points += g.point_count();
    const nlohmann::json summary = {{"model", request.model_path},
                                    {"method", st.method},
                                    {"nodes", st.nodes},
                                    {"elements", st.elements},
                                    {"iterations", st.iterations},
                                    {"residual", st.residual},
                                    {"assembly_seconds", st.assembly_seconds},
                                    {"solve_seconds", st.solve_seconds},
                                    {"grid_points", grid_points},
                                    {"grid_seconds", grid_seconds},
                                    {"total_seconds", seconds_since(t_start)},
                                    {"peak_memory_mb", peak_memory_mb()},
                                    {"files", files}};
    std::ofstream(dir / "summary.json") << summary.dump(2) << "\n";
    std::cout << "solved " << st.nodes << " nodes, " << st.elements << " elements (" << st.method << ", "
              << st.iterations << " iterations, residual " << st.residual << ") in "
              << st.assembly_seconds + st.solve_seconds << " s; wrote " << files.size() + 1 << " files to " << *out_dir
              << "\n";
  });
  return kExitOk;
  });
}

CommandRegistration registration(
    {"solve", "run the stress analysis of a model and write VTK results",
     "usage: adit solve MODEL --out DIR [--set key=value]... [--plugin ID] [--threads N]\n\n"
     "Builds the model's excavation surfaces, solves for the stresses around them\n"
     "and writes to DIR:\n"
     "  walls.vtu     the walls with point and cell data: displacement (m), stress\n"
     "                tensor, sigma1-3 and their directions (MPa, compression positive)\n"
     "  NAME.vti      each model grid with stress, sigma1-3, displacement and a mask\n"
     "                (1 inside an opening)\n"
     "  summary.json  nodes, elements, iterations, residual, times, peak memory\n\n"
     "  --set key=value   override a model value, e.g. material.E=50000 (repeatable)\n"
     "  --plugin ID       the solver component (default: the model's, or bem-solver)\n"
     "  --threads N       worker threads (0: all cores)\n\n"
     "Ctrl+C stops cleanly and leaves DIR untouched (exit code 130). Exit code 1 for\n"
     "an invalid model, 2 for bad usage or an unreadable model.\n",
     run_solve});

}  // namespace
}  // namespace adit::cli
