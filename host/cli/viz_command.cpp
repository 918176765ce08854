// `adit viz PLUGIN --input RESULT... [--param name=value]... -o OUT.vtp`:
// runs a visualizer plugin in batch on solve results (.vti grids, .vtu
// walls, a folder of them) or on a model (solved first), and writes the
// render geometry as VTK polydata that ParaView opens.
#include "arguments.h"
#include "command.h"
#include "model_solve.h"
#include "terminal_progress.h"

#include "core/io/vtk_reader.h"
#include "core/io/vtp_writer.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_registry.h"

#include <adit/visualizer.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

namespace adit::core::conformance {
void link_visualizer_battery();  // host/core/conformance/visualizer_battery.cpp
}

namespace adit::cli {

namespace {

bool has_extension(const std::filesystem::path& p, const char* ext) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ext;
}

void append(VisualInput& to, VisualInput&& from) {
  for (auto& s : from.surfaces) to.surfaces.push_back(std::move(s));
  for (auto& g : from.grids) to.grids.push_back(std::move(g));
  for (auto& p : from.point_sets) to.point_sets.push_back(std::move(p));
}

bool is_result_path(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p(path);
  return std::filesystem::is_directory(p, error) || has_extension(p, ".vti") || has_extension(p, ".vtu");
}

VisualInput read_input(const std::string& path, const std::vector<std::string>& overrides, bool force,
                       bool reuse_kept) {
  std::error_code error;
  const std::filesystem::path p(path);
  if (std::filesystem::is_directory(p, error)) {
    // A solve output folder: every .vtu and .vti in it, in name order.
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(p))
      if (has_extension(entry.path(), ".vtu") || has_extension(entry.path(), ".vti")) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error(path + ": the folder holds no .vtu or .vti results");
    VisualInput input;
    for (const auto& f : files) append(input, core::read_vtk_result(f.string()));
    return input;
  }
  if (!std::filesystem::is_regular_file(p, error)) throw UsageError("cannot read " + path);
  if (has_extension(p, ".vti") || has_extension(p, ".vtu")) return core::read_vtk_result(path);
  // Anything else is a model: solve it and evaluate its grids.
  VisualInput input;
  SolveRequest request;
  request.model_path = path;
  request.overrides = overrides;
  request.force = force;
  request.reuse_kept = reuse_kept;
  // The same walls and grids, with strength factors, that `adit solve` writes.
  with_solved_model(request, [&](const SolvedModel& solved, Progress&) {
    input.surfaces = solved.results.surfaces;
    input.grids = solved.results.grids;
  });
  return input;
}

// The visualizer by component id, or by the id of a plugin with one.
const core::ComponentEntry& find_visualizer(const core::PluginRegistry& registry, const std::string& name) {
  if (const core::ComponentEntry* e = registry.find(name); e && e->kind == Kind::Visualizer) return *e;
  const core::ComponentEntry* by_plugin = nullptr;
  for (const core::ComponentEntry& e : registry.components())
    if (e.kind == Kind::Visualizer && e.plugin_id == name) {
      if (by_plugin) throw UsageError("plugin '" + name + "' has several visualizers; name one: " + by_plugin->id + ", " + e.id);
      by_plugin = &e;
    }
  if (by_plugin) return *by_plugin;
  std::string list;
  for (const core::ComponentEntry& e : registry.components(Kind::Visualizer)) list += (list.empty() ? "" : ", ") + e.id;
  throw UsageError("no visualizer '" + name + "'; available: " + (list.empty() ? std::string("none") : list));
}

std::size_t count(const RenderGeometry& g, std::size_t& triangles, std::size_t& segments, std::size_t& glyphs) {
  triangles = segments = glyphs = 0;
  for (const RenderMesh& m : g.triangle_meshes) triangles += m.indices.size() / 3;
  for (const RenderMesh& m : g.line_sets) segments += m.indices.size() / 2;
  for (const GlyphSet& s : g.glyph_sets) glyphs += s.instances.size();
  return triangles + segments + glyphs;
}

// How many equal intervals a contour visualizer banded its triangles in
// (its "count" in "bands" mode), or 0: smooth colours or no contours.
int contour_bands(const ParamValues& params) {
  if (!params.has("mode") || !params.has("count")) return 0;
  const auto* mode = std::get_if<std::string>(&params.all().at("mode"));
  const auto* count = std::get_if<long long>(&params.all().at("count"));
  return mode && count && *mode == "bands" ? static_cast<int>(*count) : 0;
}

// Keeps the visualizer conformance battery in the program (`adit conformance`).
const bool kBatteryLinked = (core::conformance::link_visualizer_battery(), true);

int run_viz(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--force", "--no-cache", "--resolve"}, {"--out", "-o"}, {"--input", "--param", "--set"});
  const bool reuse_kept = !arguments.flag("--no-cache") && !arguments.flag("--resolve");
  const std::string& plugin = arguments.required_positional(0, "PLUGIN");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  const std::vector<std::string> inputs = arguments.repeated("--input");
  if (inputs.empty()) throw UsageError("missing --input RESULT");
  std::optional<std::string> out = arguments.option("--out");
  if (!out) out = arguments.option("-o");
  if (!out) throw UsageError("missing -o OUT.vtp");

  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const core::ComponentEntry& entry = find_visualizer(registry, plugin);
  const ParamValues params = core::values_from_assignments(entry.parameters, arguments.repeated("--param"));

  std::shared_ptr<Visualizer> visualizer = registry.create<Visualizer>(entry.id);
  const auto* field_visualizer = dynamic_cast<const FieldVisualizer*>(visualizer.get());
  RenderGeometry geometry;
  if (field_visualizer && inputs.size() == 1 && !is_result_path(inputs[0])) {
    // One model alone: its solution is the one its results came from, so
    // the visualizer may evaluate stresses at its own points.
    SolveRequest request;
    request.model_path = inputs[0];
    request.overrides = arguments.repeated("--set");
    request.force = arguments.flag("--force");
    request.reuse_kept = reuse_kept;
    with_solved_model(request, [&](const SolvedModel& solved, Progress&) {
      VisualInput input;
      input.surfaces = solved.results.surfaces;
      input.grids = solved.results.grids;
      TerminalProgress progress;
      geometry = field_visualizer->build(input, solved.solution, params, progress);
      progress.finish();
    });
  } else {
    VisualInput input;
    for (const std::string& path : inputs) append(input, read_input(path, arguments.repeated("--set"), arguments.flag("--force"), reuse_kept));
    TerminalProgress progress;
    geometry = visualizer->build(input, params, progress);
    progress.finish();
  }
  // The true values stay in the scalar array; the bands go beside them.
  core::write_vtp_file(geometry, *out, {}, core::VtkEncoding::Binary, contour_bands(params));
  std::size_t triangles, segments, glyphs;
  count(geometry, triangles, segments, glyphs);
  std::cout << entry.id << ": " << triangles << " triangles, " << segments << " line segments, " << glyphs
            << " glyphs of " << (geometry.scalar_name.empty() ? std::string("(no scalar)") : geometry.scalar_name)
            << " [" << geometry.scalar_min << ", " << geometry.scalar_max << "]"
            << (geometry.scalar_unit.empty() ? "" : " " + geometry.scalar_unit) << "; wrote " << *out << "\n";
  return kExitOk;
}

CommandRegistration registration(
    {"viz", "run a visualizer on results and write VTK polydata (.vtp)",
     "usage: adit viz PLUGIN --input RESULT [--input RESULT]... [--param name=value]...\n"
     "                -o OUT.vtp [--set key=value]... [--force] [--no-cache]\n\n"
     "Runs the visualizer PLUGIN (a component id such as adit.visualizer.isosurface,\n"
     "adit.visualizer.cutting_plane, adit.visualizer.wall_contours,\n"
     "adit.visualizer.stress_ribbons, adit.visualizer.tensor_glyphs, or the id of a\n"
     "plugin with one visualizer, such as adit.marching_cubes; `adit plugins` lists\n"
     "them) and writes what it builds to OUT.vtp,\n"
     "which ParaView opens: triangles and expanded glyphs as polygons, lines,\n"
     "point scalars and normals.\n\n"
     "  --input RESULT      a .vti grid or .vtu walls written by `adit solve`, a\n"
     "                      folder of them, or a model (solved first); repeatable.\n"
     "                      With one model alone, a visualizer that can (a cutting\n"
     "                      plane) evaluates stresses at its own points with the\n"
     "                      model's solution\n"
     "  --param name=value  a visualizer parameter (repeatable), e.g. field=sigma1\n"
     "  -o, --out OUT.vtp   the file to write\n"
     "  --set key=value     a model override when RESULT is a model (repeatable)\n"
     "  --force             solve a model RESULT even when the mesh check finds defects\n"
     "  --no-cache          solve a model RESULT again even when its kept results\n"
     "                      (MODEL.results/, see adit solve) are current (alias --resolve)\n\n"
     "Exit code 0 on success, 2 on bad usage, unreadable input or invalid parameters.\n",
     run_viz});

}  // namespace
}  // namespace adit::cli
