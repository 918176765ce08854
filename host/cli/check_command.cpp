// `adit check FILE|MODEL [--json] [--fix-orientation -o OUT]`: checks that
// excavation surfaces are closed, oriented into the rock, free of
// intersections and well shaped (host/meshcheck). FILE is a surface file read
// by its importer plugin; MODEL (.adit) has every excavation checked, surface
// files imported and recipes meshed by their mesher plugins.
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/io/report_text.h"
#include "core/mesh/excavation_builder.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"
#include "core/surface_writers/surface_writers.h"
#include "core/plugins/importer_candidates.h"
#include "meshcheck/mesh_check.h"
#include "meshcheck/report_json.h"
#include "meshcheck/tetgen_opinion.h"

#include <adit/file_checks.h>
#include <adit/importer.h>
#include <adit/mesher.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace adit::cli {
namespace {

// Unreadable input: exit 2, as for a file that cannot be opened.
class Unreadable : public Error {
 public:
  using Error::Error;
};

bool is_model_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".adit";
}

std::vector<TriangleSurface> import_surfaces(core::PluginRegistry& registry, const std::string& file,
                                             const std::string& importer_id,
                                             const std::vector<std::string>& assignments,
                                             std::vector<std::string>& warnings) {
  const std::vector<core::ComponentEntry> candidates = core::importer_candidates(registry, importer_id, file);
  // A bad parameter of the one importer is a usage error, not an unreadable file.
  if (candidates.size() == 1) core::values_from_assignments(candidates.front().parameters, assignments);
  ImportedData data;
  try {
    TerminalProgress progress;
    data = core::read_with_first_accepting(candidates, file, [&](const core::ComponentEntry& candidate) {
      const ParamValues params = core::values_from_assignments(candidate.parameters, assignments);
      std::shared_ptr<Importer> importer = registry.create<Importer>(candidate.id);
      ImportedData read = core::call_plugin(candidate.id, [&] { return importer->read(file, params, progress); });
      if (read.surfaces.empty() && candidates.size() > 1) throw Error("holds no triangle surfaces");
      return read;
    });
    progress.finish();
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    throw Unreadable(e.what());
  }
  warnings.insert(warnings.end(), data.warnings.begin(), data.warnings.end());
  if (data.surfaces.empty()) throw Unreadable(file + ": holds no triangle surfaces");
  return std::move(data.surfaces);
}

std::vector<TriangleSurface> model_surfaces(core::PluginRegistry& registry, const std::string& path,
                                            std::vector<std::string>& warnings) {
  core::Model model;
  try {
    model = core::load_model(path, {}, &warnings);
  } catch (const core::InvalidModel& e) {
    std::string all;
    for (const std::string& line : e.errors()) all += "\n  " + line;
    throw Unreadable(path + ": invalid model:" + all);
  } catch (const Error& e) {
    throw Unreadable(e.what());
  }
  std::vector<TriangleSurface> surfaces;
  for (std::size_t i = 0; i < model.excavations.size(); ++i) {
    const core::ExcavationSpec& ex = model.excavations[i];
    const std::string where = "excavations[" + std::to_string(i) + "] '" + ex.name + "'";
    if (!ex.surface.empty()) {
      auto imported = import_surfaces(registry, ex.surface, ex.importer, {}, warnings);
      for (auto& s : imported) {
        if (s.name.empty() || imported.size() == 1) s.name = ex.name;
        surfaces.push_back(std::move(s));
      }
      continue;
    }
    // a recipe is meshed and assembled as `adit mesh` does (core/mesh)
    const core::MesherFactory meshers = [&](const std::string& id) -> std::shared_ptr<const Mesher> {
      return registry.create<Mesher>(id);
    };
    try {
      TerminalProgress progress;
      core::ExcavationMesh built = core::call_plugin(
          ex.name, [&] { return core::build_excavation(model, ex, meshers, progress); });
      progress.finish();
      for (const std::string& note : built.notes) warnings.push_back(where + ": " + note);
      surfaces.push_back(std::move(built.surface));
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {
      throw Unreadable(where + ": " + e.what());
    }
  }
  if (surfaces.empty()) throw Unreadable(path + ": the model has no excavations");
  return surfaces;
}

std::string edge_text(const std::vector<TriangleSurface>& s, const core::MeshEdge& e) {
  return "'" + s[e.surface].name + "' nodes " + std::to_string(e.a) + "-" + std::to_string(e.b);
}
std::string triangle_text(const std::vector<TriangleSurface>& s, const core::MeshTriangleRef& t) {
  return "'" + s[t.surface].name + "' triangle " + std::to_string(t.triangle);
}

void print_text(const std::string& input, const std::vector<TriangleSurface>& surfaces,
                const core::MeshCheckReport& r) {
  auto line = [](const char* label, std::size_t count) {
    std::cout << "  " << label << ": " << count << (count ? "  <- defect" : "") << "\n";
  };
  auto examples = [](const auto& list, std::size_t total, auto text) {
    for (std::size_t i = 0; i < std::min<std::size_t>(list.size(), 5); ++i) std::cout << "      " << text(list[i]) << "\n";
    if (total > 5) std::cout << "      ... " << total - 5 << " more\n";
  };
  std::cout << input << ": " << r.surface_count << " surface" << (r.surface_count == 1 ? "" : "s") << ", "
            << r.node_count << " nodes, " << r.triangle_count << " triangles\n";
  std::cout << "  closed: " << (r.closed ? "yes" : "no  <- defect") << "\n";
  line("open edges", r.open_edge_count);
  examples(r.open_edges, r.open_edge_count, [&](const auto& e) { return edge_text(surfaces, e); });
  line("open boundaries (holes)", r.open_boundary_count);
  examples(r.open_boundaries, r.open_boundary_count, [&](const core::OpenBoundary& b) {
    return "'" + surfaces[b.surface].name + "' " + (b.loop ? "hole of " : "open boundary of ") +
           std::to_string(b.edges.size()) + " edges from node " + std::to_string(b.nodes.front());
  });
  line("non-manifold edges", r.nonmanifold_edge_count);
  examples(r.nonmanifold_edges, r.nonmanifold_edge_count, [&](const auto& e) { return edge_text(surfaces, e); });
  line("inconsistently oriented edges", r.inconsistent_edge_count);
  examples(r.inconsistent_edges, r.inconsistent_edge_count, [&](const auto& e) { return edge_text(surfaces, e); });
  line("misoriented surfaces", r.misoriented_surfaces.size());
  examples(r.misoriented_surfaces, r.misoriented_surfaces.size(),
           [&](std::uint32_t s) { return "'" + surfaces[s].name + "' (normals must point into the rock)"; });
  if (r.intersections_checked) {
    line("intersecting triangle pairs", r.intersecting_pair_count);
    examples(r.intersecting_pairs, r.intersecting_pair_count, [&](const core::IntersectingPair& p) {
      return triangle_text(surfaces, p.first) + " x " + triangle_text(surfaces, p.second);
    });
  } else {
    std::cout << "  intersections: not checked\n";
  }
  line("degenerate triangles", r.degenerate_count);
  examples(r.degenerate_triangles, r.degenerate_count, [&](const auto& t) { return triangle_text(surfaces, t); });
  line("invalid triangles (index out of range)", r.invalid_count);
  line("duplicate nodes", r.duplicate_count);
  examples(r.duplicate_nodes, r.duplicate_count, [&](const core::DuplicateNodes& d) {
    return "'" + surfaces[d.duplicate.surface].name + "' node " + std::to_string(d.duplicate.node) +
           " at node " + std::to_string(d.kept.node);
  });
  line("NaN / Inf coordinates", r.nonfinite_count);
  std::cout << "  max aspect ratio: " << r.max_aspect_ratio << " (limit " << r.aspect_ratio_limit << ")"
            << (r.over_limit_count ? "  <- " + std::to_string(r.over_limit_count) + " over the limit" : "") << "\n";
  examples(r.worst_aspect_ratio, std::min<std::size_t>(r.worst_aspect_ratio.size(), 5),
           [&](const core::RankedTriangle& t) { return triangle_text(surfaces, t.triangle) + ": " + std::to_string(t.value); });
  std::cout << "  min angle: " << r.min_angle_deg << " deg\n";
  std::cout << (r.valid() ? "valid\n" : "defects found\n");
}

int run_check(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--json", "--fix-orientation", "--tetgen", "--no-intersections"},
                      {"--out", "-o", "--max-aspect-ratio", "--plugin"}, {"--param"});
  const std::string& input = arguments.required_positional(0, "FILE or MODEL");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::optional<std::string> out = arguments.option("--out");
  if (!out) out = arguments.option("-o");
  const bool fix = arguments.flag("--fix-orientation");
  if (fix != out.has_value()) throw UsageError("--fix-orientation and -o OUT go together");
  core::MeshCheckOptions options;
  if (auto limit = arguments.option("--max-aspect-ratio")) {
    try {
      options.max_aspect_ratio = std::stod(*limit);
    } catch (const std::exception&) {
      throw UsageError("--max-aspect-ratio needs a number, got '" + *limit + "'");
    }
    if (!(options.max_aspect_ratio >= 1)) throw UsageError("--max-aspect-ratio must be at least 1");
  }
  options.check_intersections = !arguments.flag("--no-intersections");

  if (const std::optional<std::string> problem = not_a_data_file(input)) {
    std::cerr << "adit check: " << input << ": " << *problem << "\n";
    return kExitUsage;
  }
  std::vector<std::string> warnings;
  std::vector<TriangleSurface> surfaces;
  try {
    core::PluginRegistry registry(core::PluginRegistry::standard_folders());
    registry.rescan();
    surfaces = is_model_file(input)
                   ? model_surfaces(registry, input, warnings)
                   : import_surfaces(registry, input, arguments.option("--plugin").value_or(""),
                                     arguments.repeated("--param"), warnings);
  } catch (const Unreadable& e) {
    std::cerr << "adit check: " << e.what() << "\n";
    return kExitUsage;
  }
  for (const std::string& w : warnings) std::cerr << "adit check: warning: " << w << "\n";

  const std::size_t flipped = fix ? core::orient_into_rock(surfaces) : 0;
  core::MeshCheckReport report;
  {
    TerminalProgress progress;  // Ctrl+C: exits 130 with nothing written
    report = core::check_mesh(surfaces, options, progress);
    progress.finish();
  }
  if (fix) core::write_surface_file(*out, surfaces);
  std::optional<core::TetgenOpinion> tetgen;
  if (arguments.flag("--tetgen")) tetgen = core::tetgen_intersection_opinion(surfaces);

  if (arguments.flag("--json")) {
    std::vector<std::string> names;
    for (const TriangleSurface& s : surfaces) names.push_back(s.name);
    nlohmann::json json = core::report_to_json(report, names);
    json["input"] = input;
    json["warnings"] = warnings;
    if (fix) json["fixed"] = {{"output", *out}, {"flipped_triangles", flipped}};
    if (tetgen) {
      nlohmann::json listed = nlohmann::json::array();
      for (const auto& t : tetgen->intersecting_triangles) listed.push_back({t.surface, t.triangle});
      json["tetgen"] = {{"ran", tetgen->ran}, {"message", tetgen->message},
                        {"intersecting_pairs", tetgen->intersecting_pairs}, {"intersecting_triangles", listed}};
    }
    std::cout << core::report_text(json) << "\n";
  } else {
    print_text(input, surfaces, report);
    if (fix) std::cout << "reoriented " << flipped << " triangles; wrote " << *out << "\n";
    if (tetgen)
      std::cout << "TetGen: " << (tetgen->ran ? tetgen->message + " (" + std::to_string(tetgen->intersecting_triangles.size()) +
                                                    " triangles involved)"
                                              : "not run: " + tetgen->message)
                << "\n";
  }
  return report.valid() ? kExitOk : kExitInvalidInput;
}

CommandRegistration registration(
    {"check", "check excavation meshes: closed, oriented, no intersections, quality",
     "usage: adit check FILE|MODEL [--json] [--fix-orientation -o OUT]\n"
     "                  [--max-aspect-ratio X] [--tetgen] [--no-intersections]\n"
     "                  [--plugin ID] [--param name=value]...\n\n"
     "Checks triangle surfaces for the boundary-element solver. FILE is a surface\n"
     "file (.obj, .stl, .off, ... read by its importer plugin); MODEL is a .adit\n"
     "model whose excavations are all checked (surface files imported, recipes\n"
     "meshed). Reported: open and non-manifold edges, inconsistently oriented\n"
     "edges, surfaces whose normals do not point from the opening into the rock\n"
     "(outward), intersecting triangle pairs within and between surfaces,\n"
     "degenerate triangles, duplicate nodes, NaN/Inf coordinates, aspect ratio\n"
     "(sqrt(3) L^2 / 4A: 1 for equilateral) and minimum angle with the worst\n"
     "triangles. Nodes and triangles are numbered from 0.\n\n"
     "  --json                   machine-readable report\n"
     "  --fix-orientation -o OUT reorient the triangles into the rock and write OUT\n"
     "                           (.obj, .stl or .off); the report is of the result\n"
     "  --max-aspect-ratio X     the aspect-ratio limit (default 3)\n"
     "  --tetgen                 also ask TetGen (tetgen -d) about intersections\n"
     "  --no-intersections       skip the intersection test\n"
     "  --plugin ID, --param name=value   importer and its parameters for FILE\n\n"
     "Exit code 0 when valid, 1 when defects were found, 2 when the input cannot be\n"
     "read or on bad usage.\n",
     run_check});

}  // namespace
}  // namespace adit::cli
