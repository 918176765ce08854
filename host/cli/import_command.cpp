// `adit import FILE [--json [--summary]] [--polylines-to FRAGMENT.json]
// [--plugin ID] [--param name=value]...`: reads a file with an importer
// plugin and says what it read, by layer; as JSON with the geometry itself,
// and the polylines as a model's polyline_sets (one set per layer).
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/io/report_text.h"
#include "core/model/atomic_write.h"
#include "core/model/model_file.h"
#include "core/conformance/imported_data_checks.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"
#include "core/seismic/event_time.h"
#include "core/plugins/importer_candidates.h"

#include <adit/file_checks.h>
#include <adit/importer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

namespace adit::cli {
namespace {

struct LayerCounts {
  std::size_t polylines = 0, polyline_vertices = 0, surfaces = 0, surface_vertices = 0, triangles = 0;
};

std::map<std::string, LayerCounts> count_by_layer(const ImportedData& data) {
  std::map<std::string, LayerCounts> layers;
  for (const Polyline& p : data.polylines) {
    LayerCounts& c = layers[p.layer];
    ++c.polylines;
    c.polyline_vertices += p.points.size();
  }
  for (const TriangleSurface& s : data.surfaces) {
    LayerCounts& c = layers[s.layer];
    ++c.surfaces;
    c.surface_vertices += s.vertices.size();
    c.triangles += s.triangles.size();
  }
  return layers;
}

std::vector<std::string> attribute_names(const PointSet& set) {
  std::vector<std::string> names;
  for (const Field& f : set.attributes.fields) names.push_back(f.name);
  return names;
}

// ------------------------------------------------ point sets (event catalogues)

struct Range {
  double min = NAN, max = NAN;
  bool empty() const { return std::isnan(min); }
};

// Over the finite values of an attribute; empty when there is none.
std::optional<Range> range_of(const PointSet& set, const std::string& name) {
  const Field* f = set.attributes.find(name);
  if (!f || f->kind != FieldKind::Scalar) return std::nullopt;
  Range r;
  for (double v : f->values) {
    if (!std::isfinite(v)) continue;
    if (r.empty()) r.min = r.max = v;
    r.min = std::min(r.min, v);
    r.max = std::max(r.max, v);
  }
  return r;
}

std::map<std::string, std::size_t> nan_counts(const PointSet& set) {
  std::map<std::string, std::size_t> counts;
  for (const Field& f : set.attributes.fields) {
    std::size_t n = 0;
    for (double v : f.values) n += std::isnan(v) ? 1 : 0;
    if (n) counts[f.name] = n;
  }
  return counts;
}

// What a catalogue importer said in its warnings: the column mapping
// ("mapped columns: ...") and the rows it skipped ("skipped rows: N ...").
std::string warning_after(const ImportedData& data, const std::string& prefix) {
  for (const std::string& w : data.warnings)
    if (w.compare(0, prefix.size(), prefix) == 0) return w.substr(prefix.size());
  return {};
}
std::size_t skipped_rows(const ImportedData& data) {
  return static_cast<std::size_t>(std::strtoull(warning_after(data, "skipped rows: ").c_str(), nullptr, 10));
}

nlohmann::json point_set_json(const PointSet& set) {
  nlohmann::json j = {{"name", set.name}, {"points", set.positions.size()}, {"attributes", attribute_names(set)}};
  if (const auto t = range_of(set, "time"); t && !t->empty())
    j["time_span"] = {{"first", core::seismic::format_time(t->min)},
                      {"last", core::seismic::format_time(t->max)},
                      {"first_s", t->min},
                      {"last_s", t->max},
                      {"days", (t->max - t->min) / 86400.0}};
  if (const auto m = range_of(set, "magnitude"); m && !m->empty()) j["magnitude_range"] = {m->min, m->max};
  if (const auto e = range_of(set, "energy"); e && !e->empty()) j["energy_range_J"] = {e->min, e->max};
  j["nan_counts"] = nan_counts(set);
  return j;
}

void print_point_set(const PointSet& set) {
  std::cout << "  point set \"" << set.name << "\": " << set.positions.size() << " points";
  const auto names = attribute_names(set);
  for (std::size_t i = 0; i < names.size(); ++i) std::cout << (i ? ", " : "; attributes ") << names[i];
  std::cout << "\n";
  if (const auto t = range_of(set, "time"); t && !t->empty())
    std::cout << "    origin times " << core::seismic::format_time(t->min) << " to " << core::seismic::format_time(t->max)
              << " UTC (" << (t->max - t->min) / 86400.0 << " days)\n";
  if (const auto m = range_of(set, "magnitude"); m && !m->empty())
    std::cout << "    magnitude " << m->min << " to " << m->max << "\n";
  if (const auto e = range_of(set, "energy"); e && !e->empty())
    std::cout << "    energy " << e->min << " to " << e->max << " J\n";
  const auto nans = nan_counts(set);
  if (!nans.empty()) {
    std::cout << "    NaN values:";
    for (const auto& [name, n] : nans) std::cout << " " << name << " " << n;
    std::cout << "\n";
  }
}

nlohmann::json to_json(const std::string& file, const core::ComponentEntry& importer, const ImportedData& data) {
  nlohmann::json layers = nlohmann::json::array();
  LayerCounts total;
  for (const auto& [name, c] : count_by_layer(data)) {
    layers.push_back({{"layer", name},
                      {"polylines", c.polylines},
                      {"polyline_vertices", c.polyline_vertices},
                      {"surfaces", c.surfaces},
                      {"surface_vertices", c.surface_vertices},
                      {"triangles", c.triangles}});
    total.polylines += c.polylines;
    total.polyline_vertices += c.polyline_vertices;
    total.surfaces += c.surfaces;
    total.surface_vertices += c.surface_vertices;
    total.triangles += c.triangles;
  }
  nlohmann::json point_sets = nlohmann::json::array();
  std::size_t points = 0;
  for (const PointSet& set : data.point_sets) {
    point_sets.push_back(point_set_json(set));
    points += set.positions.size();
  }
  return {{"file", file},
          {"importer", importer.id},
          {"plugin", importer.plugin_id},
          {"length_unit", data.length_unit},
          {"layers", layers},
          {"point_sets", point_sets},
          {"totals",
           {{"polylines", total.polylines},
            {"polyline_vertices", total.polyline_vertices},
            {"surfaces", total.surfaces},
            {"surface_vertices", total.surface_vertices},
            {"triangles", total.triangles},
            {"point_sets", data.point_sets.size()},
            {"points", points}}},
          {"column_mapping", warning_after(data, "mapped columns: ")},
          {"skipped_rows", skipped_rows(data)},
          {"warnings", data.warnings}};
}

// --------------------------------------------------------------- geometry

nlohmann::json point_json(const Vec3& p) { return nlohmann::json::array({p.x, p.y, p.z}); }

nlohmann::json fields_json(const FieldSet& set) {
  nlohmann::json out = nlohmann::json::object();
  for (const Field& f : set.fields) out[f.name] = f.values;
  return out;
}

// Everything read, coordinates in the importer's length unit: polylines
// with their points, surfaces with vertices and triangles (0-based vertex
// indices), point sets with positions and attribute values.
nlohmann::json geometry_json(const ImportedData& data) {
  nlohmann::json polylines = nlohmann::json::array();
  for (const Polyline& p : data.polylines) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec3& v : p.points) points.push_back(point_json(v));
    polylines.push_back({{"name", p.name}, {"layer", p.layer}, {"closed", p.closed}, {"points", std::move(points)}});
  }
  nlohmann::json surfaces = nlohmann::json::array();
  for (const TriangleSurface& s : data.surfaces) {
    nlohmann::json vertices = nlohmann::json::array();
    for (const Vec3& v : s.vertices) vertices.push_back(point_json(v));
    surfaces.push_back({{"name", s.name}, {"layer", s.layer}, {"vertices", std::move(vertices)}, {"triangles", s.triangles}});
  }
  nlohmann::json point_sets = nlohmann::json::array();
  for (const PointSet& set : data.point_sets) {
    nlohmann::json positions = nlohmann::json::array();
    for (const Vec3& v : set.positions) positions.push_back(point_json(v));
    point_sets.push_back({{"name", set.name}, {"positions", std::move(positions)}, {"attributes", fields_json(set.attributes)}});
  }
  return {{"polylines", std::move(polylines)}, {"surfaces", std::move(surfaces)}, {"point_sets", std::move(point_sets)}};
}

// The drawing's polylines as a model's "polyline_sets", one set per layer
// (named after it; "polylines" for those without a layer), in the model
// format's own writer, so the fragment pastes into a model as it is.
core::ModelJson polyline_sets_fragment(const ImportedData& data) {
  core::Model model;
  std::map<std::string, std::size_t> set_of_layer;
  for (const Polyline& p : data.polylines) {
    const std::string name = p.layer.empty() ? "polylines" : p.layer;
    auto [it, added] = set_of_layer.emplace(name, model.polyline_sets.size());
    if (added) model.polyline_sets.push_back({name, {}});
    model.polyline_sets[it->second].polylines.push_back(p);
  }
  core::ModelJson fragment = core::ModelJson::object();
  fragment["polyline_sets"] =
      model.polyline_sets.empty() ? core::ModelJson::array() : core::model_to_json(model, ".")["polyline_sets"];
  return fragment;
}

void print_text(const std::string& file, const core::ComponentEntry& importer, const ImportedData& data) {
  std::cout << file << " (read by " << importer.id << ", lengths in " << data.length_unit << ")\n";
  const auto layers = count_by_layer(data);
  if (layers.empty() && data.point_sets.empty()) std::cout << "  nothing read\n";
  for (const auto& [name, c] : layers) {
    std::cout << "  layer \"" << name << "\": ";
    bool first = true;
    if (c.polylines) {
      std::cout << c.polylines << " polyline" << (c.polylines == 1 ? "" : "s") << " (" << c.polyline_vertices << " vertices)";
      first = false;
    }
    if (c.surfaces) {
      std::cout << (first ? "" : ", ") << c.surfaces << " surface" << (c.surfaces == 1 ? "" : "s") << " ("
                << c.surface_vertices << " vertices, " << c.triangles << " triangles)";
    }
    std::cout << "\n";
  }
  for (const PointSet& set : data.point_sets) print_point_set(set);
  if (const std::string mapping = warning_after(data, "mapped columns: "); !mapping.empty())
    std::cout << "  columns: " << mapping << "\n";
  if (!data.point_sets.empty()) std::cout << "  skipped rows: " << skipped_rows(data) << "\n";
  if (!data.warnings.empty()) {
    std::cout << "warnings:\n";
    for (const std::string& w : data.warnings) std::cout << "  " << w << "\n";
  }
}

int run_import(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--json", "--summary"}, {"--plugin", "--polylines-to"}, {"--param"});
  const std::string& file = arguments.required_positional(0, "FILE");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  if (const std::optional<std::string> problem = not_a_data_file(file)) {
    std::cerr << "adit import: " << file << ": " << *problem << "\n";
    return kExitUsage;
  }
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const std::vector<core::ComponentEntry> candidates =
      core::importer_candidates(registry, arguments.option("--plugin").value_or(""), file);
  core::ComponentEntry entry;
  ImportedData data;
  {
    TerminalProgress progress;
    data = core::read_with_first_accepting(candidates, file, [&](const core::ComponentEntry& candidate) {
      const ParamValues params = core::values_from_assignments(candidate.parameters, arguments.repeated("--param"));
      std::shared_ptr<Importer> importer = registry.create<Importer>(candidate.id);
      ImportedData read = core::call_plugin(candidate.id, [&] { return importer->read(file, params, progress); });
      entry = candidate;
      return read;
    });
    progress.finish();
  }
  const std::string problem = core::conformance::find_problem(data);
  if (arguments.flag("--json")) {
    nlohmann::json report = to_json(file, entry, data);
    if (!arguments.flag("--summary")) report["geometry"] = geometry_json(data);
    std::cout << core::report_text(report) << "\n";
  } else {
    print_text(file, entry, data);
  }
  if (!problem.empty()) {
    std::cerr << "adit import: " << file << ": the importer returned invalid data: " << problem << "\n";
    return kExitInvalidInput;
  }
  if (const std::optional<std::string> fragment = arguments.option("--polylines-to")) {
    if (data.length_unit != "m")
      std::cerr << "adit import: warning: " << file << " is in " << data.length_unit
                << ", models are in metres: check the importer's unit parameter\n";
    core::atomic_write(*fragment, polyline_sets_fragment(data).dump(1) + "\n");
    if (!arguments.flag("--json"))
      std::cout << "wrote " << data.polylines.size() << " polylines to " << *fragment << " as polyline_sets\n";
  }
  return kExitOk;
}

CommandRegistration registration(
    {"import", "read a file with an importer plugin and list what it holds",
     "usage: adit import FILE [--json [--summary]] [--polylines-to FRAGMENT.json]\n"
     "                   [--plugin ID] [--param name=value]...\n\n"
     "Reads FILE with the importer for its extension (or the one named by --plugin;\n"
     "`adit plugins` lists them) and prints what it read: polylines, vertices,\n"
     "surfaces and triangles by layer, point sets, and the importer's warnings. For\n"
     "point sets (event catalogues): the number of events, the first and last origin\n"
     "time (UTC), the magnitude and energy ranges, NaN values per attribute, how the\n"
     "columns were mapped and how many rows were skipped.\n\n"
     "  --json               machine-readable output, with the geometry itself under\n"
     "                       \"geometry\": polylines (name, layer, closed, points),\n"
     "                       surfaces (vertices, triangles as 0-based indices) and\n"
     "                       point sets (positions, attribute values)\n"
     "  --summary            with --json: the counts only, no geometry\n"
     "  --polylines-to FILE  write the polylines as a model fragment\n"
     "                       {\"polyline_sets\": [...]}, one set per layer named after\n"
     "                       it, in the model format: paste it into a model and name\n"
     "                       the sets in an excavation's recipe (a DXF mine plan\n"
     "                       becomes an extrusion recipe)\n"
     "  --plugin ID          the importer to use\n"
     "  --param name=value   an importer parameter (repeatable)\n\n"
     "Exit code 0 on success, 1 when the importer returned invalid data, 2 on bad\n"
     "usage or a file that cannot be read.\n",
     run_import});

}  // namespace
}  // namespace adit::cli
