// `adit mesh MODEL -o OUT.{obj,stl,vtu}`: builds every excavation's surface
// from its recipe (core/mesh/excavation_builder.h) and writes them all;
// excavations given as surface files are imported and written along.
// --file-axes writes them in another axis convention (<adit/viz/axes.h>).
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/io/vtk_writer.h"
#include "core/mesh/model_excavations.h"
#include "core/model/model_file.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"
#include "core/surface_writers/file_axes.h"
#include "core/surface_writers/surface_writers.h"

#include <adit/importer.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace adit::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

int run_mesh(const std::vector<std::string>& args) {
  Arguments a(args, {}, {"--out", "-o", "--only", "--file-axes"});
  const std::string model_path = a.required_positional(0, "MODEL");
  const auto out = a.option("--out") ? a.option("--out") : a.option("-o");
  if (!out) throw UsageError("mesh: give the output file with -o OUT.obj|.stl|.vtu");
  const std::string ext = lower_extension(*out);
  if (ext != ".obj" && ext != ".stl" && ext != ".vtu") throw UsageError("mesh: the output must end in .obj, .stl or .vtu");

  core::Model model;
  try {
    model = core::load_model(model_path);
  } catch (const core::InvalidModel& e) {
    std::cerr << model_path << ": invalid model\n";
    for (const std::string& line : e.errors()) std::cerr << "  " << line << "\n";
    return kExitInvalidInput;
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  adit::FileAxisMapping file_axes;
  try {
    if (a.option("--file-axes")) file_axes = adit::parse_file_axis_mapping(*a.option("--file-axes"), model.axes);
  } catch (const Error& e) {
    throw UsageError(std::string("mesh: --file-axes: ") + e.what());
  }
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  std::vector<TriangleSurface> surfaces;
  try {
    for (const core::ExcavationSpec& ex : model.excavations) {
      if (a.option("--only") && ex.name != *a.option("--only")) continue;
      const auto start = std::chrono::steady_clock::now();
      TerminalProgress progress;
      core::ModelExcavation built = core::model_excavation(model, ex, registry, progress);
      progress.finish();
      if (!built.from_recipe) {
        std::cout << ex.name << ": imported from " << ex.surface << "\n";
      } else {
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const core::ExcavationMesh& mesh = built.build;
        std::cout << ex.name << ": " << mesh.surface.triangles.size() << " triangles, "
                  << mesh.surface.vertices.size() << " nodes from " << ex.recipe.size() << " parts ("
                  << mesh.merged_nodes << " nodes welded, " << mesh.split_triangles
                  << " T-junctions repaired) in " << static_cast<long>(ms) << " ms\n";
        for (const std::string& note : mesh.notes) std::cout << "  note: " << note << "\n";
      }
      for (TriangleSurface& s : built.surfaces) surfaces.push_back(std::move(s));
    }
  } catch (const Cancelled&) {
    std::cerr << "mesh: cancelled\n";
    return 130;
  } catch (const Error& e) {
    std::cerr << model_path << ": " << e.what() << "\n";
    return kExitInvalidInput;
  }
  if (surfaces.empty()) {
    std::cerr << model_path << ": no excavation to mesh\n";
    return kExitInvalidInput;
  }
  try {
    if (ext == ".vtu") {
      core::write_vtu(*out, core::in_file_axes(std::move(surfaces), file_axes));
    } else {
      core::write_surface_file(*out, surfaces, file_axes);
    }
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  std::cout << "wrote " << *out << "\n";
  if (!adit::is_identity(file_axes))
    std::cout << "file axes: " << adit::mapping_text(file_axes) << " (read it back with --param axes='"
              << adit::mapping_text(file_axes) << "')\n";
  return kExitOk;
}

CommandRegistration reg({"mesh", "build every excavation's surface from its recipe",
                         "usage: adit mesh MODEL -o OUT.{obj,stl,vtu} [--only NAME] [--file-axes AXES]\n"
                         "Runs each excavation's recipe (extrusions, skins, faces), welds the parts\n"
                         "into one closed surface per excavation, oriented into the rock, and\n"
                         "writes them all.\n\n"
                         "  --only NAME        mesh one excavation\n"
                         "  --file-axes AXES   write in another axis convention: either the world\n"
                         "                     direction of the file's x, y, z (\"north,east,down\")\n"
                         "                     or, as the importers' axes parameter takes it, the\n"
                         "                     file axis that becomes each model axis (\"y x -z\").\n"
                         "                     A mapping that mirrors reverses the triangle windings,\n"
                         "                     so normals still point into the rock. Importing the\n"
                         "                     file with --param axes='<the printed mapping>' gives\n"
                         "                     back the model coordinates.\n\n"
                         "Exit codes: 0 written, 1 invalid model or meshing failed, 2 usage/unreadable.\n",
                         run_mesh});

}  // namespace
}  // namespace adit::cli
