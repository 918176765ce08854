// `adit solve MODEL --out DIR [--set key=value]... [--plugin ID] [--threads N]`:
// runs the stress analysis of a model and writes walls.vtu, one .vti per
// grid and summary.json, with strength factors when the material has a
// failure criterion. The model-to-results pipeline is model_solve.h.
#include "arguments.h"
#include "command.h"
#include "model_solve.h"

#include "core/analysis/analysis_pipeline.h"
#include "core/io/result_file_name.h"
#include "core/io/result_set.h"
#include "core/io/vtk_writer.h"
#include "core/model/atomic_write.h"
#include "core/model/field_stress.h"
#include "core/plugins/parameter_parsing.h"
#include "core/model/param_json.h"
#include <adit/viz/principal_stress.h>
#include "core/strength/strength_factor.h"

#include <adit/solver.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

namespace adit::cli {
namespace {

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// The smallest strength factor at a wall node (NaN when every value is NaN).
double lowest_wall_factor(const std::vector<TriangleSurface>& walls) {
  double lowest = std::numeric_limits<double>::quiet_NaN();
  for (const TriangleSurface& wall : walls)
    if (const Field* f = wall.point_fields.find(core::kStrengthFactorField))
      for (double v : f->values)
        if (!std::isnan(v) && !(v >= lowest)) lowest = v;
  return lowest;
}

// summary.json's record of the criterion, or null without one.
nlohmann::ordered_json strength_summary(const MaterialStrength* strength, const std::vector<TriangleSurface>& walls) {
  if (!strength) return nullptr;
  const double lowest = lowest_wall_factor(walls);
  return {{"criterion", strength->criterion},
          {"plugin", strength->plugin},
          {"method", core::strength_method_name(strength->options.method)},
          {"parameters", core::params_to_json(strength->parameters)},
          {"ceiling", strength->options.ceiling},
          {"lowest_on_walls", std::isnan(lowest) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(lowest)}};
}

// What the result files say about the run: the model, its far field (when
// uniform: with gravity it varies with depth), the solver and its settings.
core::ResultMetadata result_metadata(const SolvedModel& solved, const SolveRequest& request) {
  core::ResultMetadata metadata;
  metadata.model_name = std::filesystem::path(request.model_path).filename().string();
  const FieldStress field = core::to_field_stress(solved.model.field_stress, solved.model.axes);
  if (!field.gravitational) metadata.far_field = field.stress;
  metadata.solver_id = core::solver_id_or_default(request.plugin.value_or(solved.model.analysis.solver));
  for (const auto& [name, value] : solved.model.analysis.parameters.all())
    metadata.solver_settings.emplace_back(name, core::format_value(value));
  return metadata;
}

int run_solve(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--force"}, {"--out", "-o", "--plugin", "--threads"}, {"--set"});
  SolveRequest request;
  request.model_path = arguments.required_positional(0, "MODEL");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::optional<std::string> out_dir = arguments.option("--out");
  if (!out_dir) out_dir = arguments.option("-o");
  if (!out_dir) throw UsageError("missing --out DIR");
  request.overrides = arguments.repeated("--set");
  request.plugin = arguments.option("--plugin");
  request.threads = arguments.option("--threads");
  request.force = arguments.flag("--force");
  request.reuse_kept = false;  // the one command that always solves; it keeps what it solved

  return exit_code_of("solve", [&] {
  with_solved_model(request, [&](const SolvedModel& solved, Progress& progress) {
    const Solution& solution = solved.solution;
    const std::vector<TriangleSurface>& walls = solved.results.surfaces;
    const std::vector<Grid3D>& grids = solved.results.grids;
    const double grid_seconds = solved.results_seconds;
    // Everything is computed: only now touch the output folder, as a unit
    // (core/io/result_set.h): Ctrl+C while writing leaves the old results.
    const std::filesystem::path dir(*out_dir);
    core::ResultSet result_set(dir, progress);
    const core::ResultMetadata metadata = result_metadata(solved, request);
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    solved.timing.time("writing", [&] {
      progress.report(0.0, "writing results");
      core::write_vtu(result_set.stage("walls.vtu"), walls, metadata);
      files.push_back("walls.vtu");
      for (std::size_t g = 0; g < grids.size(); ++g) {
        progress.report(double(g + 1) / double(grids.size() + 1), "writing results");
        const std::string leaf = core::result_file_name(grids[g].name, g) + ".vti";
        core::write_vti(result_set.stage(leaf), grids[g], metadata);
        files.push_back(leaf);
      }
    });
    const SolveStats st = solution.stats();
    // The whole wait up to here, with its parts: what summary.json and the
    // last line say.
    const core::TimingSummary timing = solved.timing.summary();
    solved.timing.mark_reported();
    nlohmann::ordered_json timing_parts = nlohmann::ordered_json::array();
    for (const core::TimedPart& part : timing.parts) timing_parts.push_back({{"name", part.name}, {"seconds", part.seconds}});
    std::size_t grid_points = 0;
    for (const Grid3D& g : grids) grid_points += g.point_count();
    const nlohmann::ordered_json summary = {{"model", request.model_path},
                                            {"method", st.method},
                                            {"nodes", st.nodes},
                                            {"elements", st.elements},
                                            {"iterations", st.iterations},
                                            {"residual", st.residual},
                                            {"assembly_seconds", st.assembly_seconds},
                                            {"solve_seconds", st.solve_seconds},
                                            {"grid_points", grid_points},
                                            {"grid_seconds", grid_seconds},
                                            {"total_seconds", timing.total_seconds},
                                            {"timing", timing_parts},
                                            {"peak_memory_mb", peak_memory_mb()},
                                            {"strength_factor", strength_summary(solved.strength, walls)},
                                            {"files", files}};
    // A path with bytes that are not UTF-8 is written with U+FFFD in their place.
    result_set.commit("summary.json",
                      summary.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    std::cout << "solved " << st.nodes << " nodes, " << st.elements << " elements (" << st.method << ", "
              << st.iterations << " iterations, residual " << st.residual << "; assembly " << st.assembly_seconds
              << " s, solution " << st.solve_seconds << " s); wrote " << files.size() + 1 << " files to " << *out_dir
              << "\n";
    if (solved.strength)
      std::cout << "strength factor by " << solved.strength->criterion << " ("
                << core::strength_method_name(solved.strength->options.method) << "): lowest on the walls "
                << lowest_wall_factor(walls) << "\n";
    std::cout << "time: " << timing.text() << "\n";
  });
  return kExitOk;
  });
}

CommandRegistration registration(
    {"solve", "run the stress analysis of a model and write VTK results",
     "usage: adit solve MODEL --out DIR [--set key=value]... [--plugin ID] [--threads N]\n"
     "                  [--force]\n\n"
     "Builds the model's excavation surfaces, checks them as `adit check` does (a\n"
     "mesh with holes, flipped or intersecting triangles, duplicate or NaN nodes is\n"
     "refused with its defects named, exit code 1), solves for the stresses around\n"
     "them and writes to DIR:\n"
     "  walls.vtu     the walls with point and cell data: displacement (m), stress\n"
     "                tensor, sigma1-3 and their directions (MPa, compression positive)\n"
     "  NAME.vti      each model grid with stress, sigma1-3, displacement and a mask\n"
     "                (1 inside an opening)\n"
     "  summary.json  nodes, elements, iterations, residual, times, peak memory, and\n"
     "                the failure criterion and strength factor method used\n\n"
     "When the model's material assigns a failure criterion (\"material\": {...,\n"
     "\"criterion\": {\"plugin\": ID, \"parameters\": {...}}}), walls.vtu (point and\n"
     "cell data) and every NAME.vti also get a strength_factor field, by the method\n"
     "of \"analysis\": {\"strength_factor\": \"stress_ratio\" or \"shear_ratio\"}\n"
     "(docs/strength-factor.md); values above 1000 are stored as 1000, NaN inside\n"
     "openings. ID is a criterion's component id\n"
     "(adit.failure_criterion.mohr_coulomb) or its plugin's id (adit.mohr_coulomb).\n\n"
     "  --set key=value   override a model value (repeatable), e.g. material.E=50000\n"
     "                    or material.criterion.parameters.cohesion=8\n"
     "  --plugin ID       the solver component (default: the model's, or adit.solver.bem)\n"
     "  --threads N       worker threads (0: all cores)\n"
     "  --force           solve even when the mesh check finds defects (the results\n"
     "                    are then wrong; for studying a defect, never for design)\n\n"
     "The solution (enough to evaluate any point again) and the grids are also kept\n"
     "beside the model, in MODEL.results/ (the model file's name with .results),\n"
     "with a fingerprint of what they depend on: the meshes, the material, the\n"
     "solver, its parameters and the plugin's version. adit render, viz and probe\n"
     "use them while they are current (\"adit: using results from ... (solved\n"
     "DATE)\" on stderr) and solve again, saying why, when any of those changed or\n"
     "the folder is damaged. A new far field needs no solve (superposition): the\n"
     "kept solution follows it and the grids are evaluated again. Runs with --set\n"
     "are not kept. adit solve itself always solves.\n\n"
     "Grids are checked against the memory available before the solve (512 bytes\n"
     "per point); too large, they are refused with exit code 3, as is a model whose\n"
     "solve would not fit. Ctrl+C stops cleanly, while writing too, and leaves DIR\n"
     "as it was (exit code 130): files are written into a staging folder in DIR and\n"
     "moved in when all are complete, summary.json last. Exit code 1 for an invalid\n"
     "model (including a criterion parameter out of its range), 2 for bad usage or\n"
     "an unreadable model.\n",
     run_solve});

}  // namespace
}  // namespace adit::cli
