// `adit render MODEL|RESULT|SURFACE_FILE -o pic.png [--layer PLUGIN:name=value,...]`:
// a picture without any window (EGL surfaceless), for reports, servers and
// CI. Visual layers run on the model's solve results (solved first when
// layers are asked for) or on a result file (.vtu / .vti from `adit solve`).
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/document_analysis.h"
#include "core/analysis/kept_analysis.h"
#include "core/io/vtk_reader.h"
#include "core/model/field_stress.h"
#include "core/model/model_file.h"
#include "core/plugins/plugin_registry.h"
#include "core/seismic/event_selection.h"
#include "core/seismic/event_time.h"
#include "render/document_loading.h"
#include "render/document_scene.h"
#include "render/level_plans.h"
#include "render/offscreen_render.h"
#include "render/visual_layers.h"

#include <adit/error.h>
#include <adit/viz/principal_stress.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace adit::cli {
namespace {

int parse_size(const std::optional<std::string>& text, int fallback, const char* what) {
  if (!text) return fallback;
  try {
    std::size_t used = 0;
    const int value = std::stoi(*text, &used);
    if (used == text->size() && value >= 16 && value <= 8192) return value;
  } catch (const std::exception&) {
  }
  throw UsageError(std::string(what) + " must be a whole number of pixels from 16 to 8192, not '" +
                   *text + "'");
}

bool is_result_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".vtu" || ext == ".vti";
}

bool has_results(const core::Document& document) {
  return document.find_by_name(core::EntityKind::Dataset, core::kResultsDatasetName) != core::kNoEntity;
}

// The first display when no layer is named: wall contours of sigma1 (or a
// cutting plane through a grid-only result), when that plugin is loaded.
void add_default_layer(const core::PluginRegistry& registry, core::Document& document) {
  const core::DatasetData& results =
      std::get<core::DatasetData>(document.at(document.find_by_name(core::EntityKind::Dataset, core::kResultsDatasetName)).data);
  const char* plugin = !results.surfaces.empty() ? "adit.visualizer.wall_contours" : !results.grids.empty() ? "adit.visualizer.cutting_plane" : nullptr;
  if (!plugin || !registry.find(plugin)) return;  // scene_from_document colours the walls instead
  document.add(plugin, render::layer_data(registry, {plugin, {"field=sigma1"}}));
}

// The document's analysis, with strength factors when its material has a
// criterion, stored as its results; returns its solution for the layers.
// The model's kept results are used when current (unless `reuse` is
// false), and a solve is kept (core/analysis/kept_analysis.h).
std::shared_ptr<const Solution> solve_into(const core::PluginRegistry& registry, core::Document& document,
                                           const std::string& model_path, bool force, bool reuse) {
  TerminalProgress progress;
  core::AnalysisRequest request = core::document_analysis_request(document);
  request.accept_defective_meshes = force;
  const std::unique_ptr<core::MaterialStrength> strength = core::request_strength(registry, request);
  const core::KeptRunOptions kept{core::kept_results_folder(model_path), reuse, true};
  const core::KeptLog log = [&](const std::string& line) {
    progress.finish();
    std::cerr << "adit render: " << line << "\n";
  };
  core::KeptAnalysisRun kept_run;
  try {
    kept_run = core::run_or_reuse_analysis(registry, request, strength.get(), progress, kept, log);
  } catch (...) {
    progress.finish();
    throw;
  }
  core::AnalysisRun& run = kept_run.run;
  core::store_results(document, std::move(run.results));
  progress.finish();
  for (const std::string& warning : run.solved.warnings) std::cerr << "adit render: warning: " << warning << "\n";
  const SolveStats stats = run.solved.solution->stats();
  std::cout << (kept_run.reused ? "kept results of " : "solved ") << stats.nodes << " nodes (" << stats.method
            << ", " << stats.iterations << " iterations)\n"
            << "time: " << run.timing.summary().text() << "\n";
  return std::shared_ptr<const Solution>(std::move(run.solved.solution));
}

// --title auto: what the picture shows, from the input's name, the fields of
// its colour bars and the far field's principal stresses.
std::string auto_title(const std::string& input, const core::Document& document, const render::Scene& scene) {
  std::ostringstream title;
  title << std::filesystem::path(input).filename().string();
  for (const render::ColourBar& bar : scene.colour_bars)
    title << "  |  " << bar.title << (bar.unit.empty() ? "" : " (" + bar.unit + ")");
  if (render::is_model_file(input)) {
    const core::DocumentSettings& settings = document.settings();
    const FieldStress field = core::to_field_stress(settings.field_stress, settings.axes);
    const viz::PrincipalStresses p = viz::principal_stresses(field.stress);
    title << std::fixed << std::setprecision(1) << "  |  far field " << p.values[0] << " / " << p.values[1] << " / "
          << p.values[2] << " MPa" << (field.gravitational ? " at the reference elevation" : "");
  }
  return title.str();
}

double time_option(const std::string& name, const std::string& text) {
  const std::optional<double> t = core::seismic::parse_time(text);
  if (!t)
    throw UsageError(name + " needs a time like 2016-10-26T03:15:00 (UTC) or seconds since 1970, got '" + text + "'");
  return *t;
}

// --colour-by, --size-by, --from, --to, --magnitude: how event catalogues
// are drawn (every catalogue of the input alike).
render::EventDisplay event_display(const Arguments& arguments) {
  render::EventDisplay display;
  if (auto colour = arguments.option("--colour-by")) display.colour_by = *colour;
  if (auto size = arguments.option("--size-by")) {
    display.size_by = render::parse_event_size(*size);
    if (!display.size_by) throw UsageError("--size-by is magnitude, energy or none, not '" + *size + "'");
  }
  if (auto from = arguments.option("--from")) display.filter.from = time_option("--from", *from);
  if (auto to = arguments.option("--to")) display.filter.to = time_option("--to", *to);
  if (display.filter.from && display.filter.to && *display.filter.to < *display.filter.from)
    throw UsageError("--to is before --from");
  if (auto range = arguments.option("--magnitude")) {
    const std::size_t comma = range->find(',');
    char* end_min = nullptr;
    char* end_max = nullptr;
    const std::string min_text = range->substr(0, comma);
    const std::string max_text = comma == std::string::npos ? "" : range->substr(comma + 1);
    const double lo = std::strtod(min_text.c_str(), &end_min), hi = std::strtod(max_text.c_str(), &end_max);
    if (min_text.empty() || max_text.empty() || *end_min || *end_max || !std::isfinite(lo) || !std::isfinite(hi))
      throw UsageError("--magnitude needs MIN,MAX, got '" + *range + "'");
    if (hi < lo) throw UsageError("--magnitude: MAX is below MIN");
    display.filter.min_magnitude = lo;
    display.filter.max_magnitude = hi;
  }
  return display;
}

// Events shown of each catalogue, on stdout; a colour attribute a catalogue
// lacks is an error naming it.
void report_events(const core::Document& document, const render::EventDisplay& display) {
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const core::Entity& entity = document.at(id);
    for (const PointSet& points : std::get<core::DatasetData>(entity.data).point_sets) {
      if (!core::seismic::is_event_catalogue(points)) continue;
      const render::EventGlyphs glyphs = render::event_glyphs(points, display, entity.name);
      std::cout << entity.name << ": " << glyphs.events.size() << " of " << glyphs.total << " events shown, coloured by "
                << render::colour_attribute(points, display) << ", sized by "
                << render::event_size_name(render::size_law(points, display)) << "\n";
    }
  }
}

// --level-plan NAME: the model must have opened that plan (its layer and
// its drawing); a usage error lists the plans it has.
void require_level_plan(const core::Document& document, const std::string& plan) {
  const bool layer = document.find_by_name(core::EntityKind::VisualLayer, plan) != core::kNoEntity;
  const bool drawing = document.find_by_name(core::EntityKind::PolylineSet, render::drawing_name(plan)) != core::kNoEntity;
  if (layer && drawing) return;
  std::string plans;
  for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) {
    const std::string& name = document.at(id).name;
    if (document.find_by_name(core::EntityKind::PolylineSet, render::drawing_name(name)) != core::kNoEntity)
      plans += (plans.empty() ? "" : ", ") + ("'" + name + "'");
  }
  throw UsageError("no level plan '" + plan + "' in the model (level plans: " + (plans.empty() ? "none" : plans) + ")");
}

// Whether the plan's field needs the solve: not when its grid is one an
// importer read (velocity, confidence) or a density grid, holding the field
// itself; a field on one of the model's grids (stresses, strength factors)
// or on no grid at all comes from the solution.
bool level_plan_needs_solution(const core::Document& document, const std::string& plan) {
  const auto& layer =
      std::get<core::VisualLayerData>(document.at(document.find_by_name(core::EntityKind::VisualLayer, plan)).data);
  auto parameter = [&](const char* name) {
    if (!layer.parameters.has(name)) return std::string();
    const auto* text = std::get_if<std::string>(&layer.parameters.all().at(name));
    return text ? *text : std::string();
  };
  const std::string field = parameter("field"), grid_name = parameter("grid");
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    if (document.at(id).name == core::kResultsDatasetName) continue;
    for (const Grid3D& grid : std::get<core::DatasetData>(document.at(id).data).grids)
      if ((grid_name.empty() || grid.name == grid_name) && grid.fields.find(field)) return false;
  }
  return true;
}

int run_render(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--wireframe", "--force", "--scale-bar", "--no-cache", "--resolve"},
                      {"-o", "--out", "--view", "--width", "--height", "--colour-map", "--title", "--colour-by",
                       "--size-by", "--from", "--to", "--magnitude", "--level-plan"},
                      {"--layer"});
  const std::string& input = arguments.required_positional(0, "MODEL, RESULT or SURFACE_FILE");
  if (arguments.positional().size() > 1)
    throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::optional<std::string> out = arguments.option("-o");
  if (!out) out = arguments.option("--out");
  if (!out) throw UsageError("missing -o FILE.png");

  render::PictureOptions picture;
  picture.width = parse_size(arguments.option("--width"), picture.width, "--width");
  picture.height = parse_size(arguments.option("--height"), picture.height, "--height");
  if (auto view = arguments.option("--view")) {
    const auto preset = render::parse_view(*view);
    if (!preset) throw UsageError("unknown view '" + *view + "'; use plan, north, east, south, west or iso");
    picture.view = *preset;
  }
  picture.scale_bar = arguments.flag("--scale-bar");
  render::SceneOptions scene_options;
  scene_options.wireframe = arguments.flag("--wireframe");
  if (auto map = arguments.option("--colour-map")) {
    const auto id = render::parse_colour_map(*map);
    if (!id) throw UsageError("unknown colour map '" + *map + "'");
    scene_options.colour_map = *id;
  }
  scene_options.events.defaults = event_display(arguments);
  if (auto map = arguments.option("--colour-map")) scene_options.events.defaults.colour_map = scene_options.colour_map;
  std::vector<render::LayerSpec> layer_specs;
  for (const std::string& text : arguments.repeated("--layer")) {
    try {
      layer_specs.push_back(render::parse_layer_spec(text));
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
  }

  std::error_code error;
  if (!std::filesystem::is_regular_file(input, error)) {
    std::cerr << "adit render: cannot read " << input << "\n";
    return kExitUsage;
  }
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  core::Document document;
  std::shared_ptr<const Solution> solution;  // when solved here
  try {
    // Checked before any solve, so a typo costs nothing.
    std::vector<core::VisualLayerData> layers;
    for (const render::LayerSpec& spec : layer_specs) layers.push_back(render::layer_data(registry, spec));
    if (render::is_model_file(input)) {
      {
        TerminalProgress progress;
        std::vector<std::string> warnings;
        render::open_model(input, registry, document, progress, &warnings);
        progress.finish();
        for (const std::string& w : warnings) std::cerr << "adit render: warning: " << w << "\n";
      }
      const std::optional<std::string> plan = arguments.option("--level-plan");
      if (plan) {
        require_level_plan(document, *plan);
        // The picture shows the plan alone: the other layers are not built.
        for (core::EntityId id : document.ids(core::EntityKind::VisualLayer))
          if (document.at(id).name != *plan) document.remove(id);
      }
      // A level plan alone solves only for a field the solution gives.
      const bool wants_layers =
          !layer_specs.empty() ||
          (plan ? level_plan_needs_solution(document, *plan) : !document.ids(core::EntityKind::VisualLayer).empty());
      if (wants_layers && !has_results(document)) solution = solve_into(registry, document, input, arguments.flag("--force"),
                            !arguments.flag("--no-cache") && !arguments.flag("--resolve"));
    } else if (is_result_file(input)) {
      const VisualInput result = core::read_vtk_result(input);
      core::DatasetData dataset;
      dataset.surfaces = result.surfaces;
      dataset.grids = result.grids;
      document.add(core::kResultsDatasetName, std::move(dataset));
    } else {
      TerminalProgress progress;
      const ImportedData data = render::import_file(registry, input, "", progress);
      progress.finish();
      for (auto& [name, entity] : render::entities_from_import(input, "", data))
        document.add(name, std::move(entity));
    }
    if (!layer_specs.empty()) {
      // The layers asked for replace the model's own.
      for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) document.remove(id);
      for (core::VisualLayerData& layer : layers)
        document.add(document.unique_name(core::EntityKind::VisualLayer, layer.plugin), std::move(layer));
    } else if (has_results(document) && document.ids(core::EntityKind::VisualLayer).empty()) {
      add_default_layer(registry, document);
    }
    report_events(document, scene_options.events.defaults);
  } catch (const core::InvalidModel& e) {
    for (const std::string& line : e.errors()) std::cerr << "adit render: " << line << "\n";
    return kExitInvalidInput;
  } catch (const core::UnreadableModel& e) {
    std::cerr << "adit render: " << e.what() << "\n";
    return kExitUsage;
  } catch (const Cancelled&) {
    throw;
  } catch (const NotEnoughMemory& e) {
    std::cerr << "adit render: not enough memory: " << e.what() << "\n";
    return kExitNotEnoughMemory;
  } catch (const Error& e) {
    std::cerr << "adit render: " << e.what() << "\n";
    return kExitInvalidInput;
  }

  render::VisualLayerBuilder builder(registry);
  builder.set_solution(solution);
  std::vector<std::string> layer_errors;
  render::Scene scene = render::scene_with_layers(document, builder, scene_options, layer_errors);
  if (auto plan = arguments.option("--level-plan")) {
    // The plan alone, seen from above unless another view was asked for.
    render::keep_level_plan(scene, *plan);
    if (!arguments.option("--view")) picture.view = *render::parse_view("plan");
  }
  for (const std::string& e : layer_errors) std::cerr << "adit render: " << e << "\n";
  if (!layer_errors.empty()) return kExitInvalidInput;
  if (scene.empty()) {
    std::cerr << "adit render: " << input << " holds nothing to draw\n";
    return kExitInvalidInput;
  }
  if (auto title = arguments.option("--title")) picture.title = *title == "auto" ? auto_title(input, document, scene) : *title;
  render::write_png(render::render_picture(scene, picture), *out);
  std::cout << "wrote " << *out << " (" << picture.width << "x" << picture.height << ", "
            << render::view_name(picture.view) << " view)\n";
  return kExitOk;
}

CommandRegistration registration(
    {"render", "draw a model, its results or a surface file into a PNG, without a display",
     "usage: adit render MODEL|RESULT|SURFACE_FILE -o PIC.png [--view NAME] [--width W --height H]\n"
     "                   [--layer PLUGIN[:name=value,...]]... [--wireframe] [--colour-map NAME]\n"
     "                   [--title TEXT|auto] [--scale-bar] [--force] [--no-cache] [--level-plan NAME]\n"
     "                   [--colour-by ATTR] [--size-by magnitude|energy|none]\n"
     "                   [--from T0] [--to T1] [--magnitude MIN,MAX]\n\n"
     "Draws the excavations, polylines and datasets of a model (.adit), a result file\n"
     "of `adit solve` (walls.vtu, GRID.vti), or what an importer reads from a file\n"
     "(OBJ, STL, OFF, ...), with visual layers and their colour bar, and writes a\n"
     "PNG. Uses EGL surfaceless rendering, so it needs no X display.\n\n"
     "  -o, --out FILE      the picture to write\n"
     "  --layer SPEC        a visualizer and its parameters (repeatable), e.g.\n"
     "                        --layer adit.visualizer.wall_contours:field=sigma1,count=12\n"
     "                        --layer adit.visualizer.cutting_plane:orientation=east-west,positions=0,10\n"
     "                        --layer adit.visualizer.isosurface:field=sigma1,values=20\n"
     "                      A model is solved first (by the model's solver, or\n"
     "                      adit.solver.bem) when layers are drawn, with strength\n"
     "                      factors when its material has a criterion, or its\n"
     "                      results kept by an earlier solve are used when current\n"
     "                      (MODEL.results/, see adit solve). Without\n"
     "                      --layer: the model's own layers, or wall contours of\n"
     "                      sigma1 for a result file.\n"

     "  --view NAME         plan (looking down, north up), north, east, south, west\n"
     "                      (looking towards that direction), all orthographic, or\n"
     "                      iso (default, perspective)\n"
     "  --width W           picture size in pixels (default 1280 x 800)\n"
     "  --height H\n"
     "  --wireframe         draw triangle edges over the surfaces\n"
     "  --colour-map NAME   viridis (default), plasma, inferno, coolwarm, jet\n"
     "  --title TEXT        a title at the top left; 'auto': the file, the fields shown\n"
     "                      and the far field's principal stresses\n"
     "  --scale-bar         a scale bar in metres (plan and the horizontal views, which\n"
     "                      are orthographic; iso is perspective and gets none)\n"
     "  --force             solve even when the mesh check finds defects (wrong results;\n"
     "                      without it such a model is refused, exit code 1)\n"
     "  --no-cache          solve again even when the model's kept results are\n"
     "                      current, and keep the new ones (alias --resolve)\n"
     "  --level-plan NAME   only the model's level plan NAME (its drawing at its\n"
     "                      elevation over its field contoured on a horizontal plane\n"
     "                      there), in the plan view unless --view says otherwise\n\n"
     "Seismic event catalogues (datasets read by a catalogue importer) are drawn as\n"
     "spheres (impostors: one point each, shaded as the exact sphere):\n"
     "  --colour-by ATTR    the attribute that colours them, with its own colour bar:\n"
     "                      magnitude (default), energy (as log10 J), time (days\n"
     "                      since the first event) or any other numeric column\n"
     "  --size-by LAW       magnitude (default): radius ~ 10^(M/2); energy: radius ~\n"
     "                      E^(1/3); none: all alike. The largest event of the\n"
     "                      catalogue gets 1/40 of its extent, the smallest 1/400.\n"
     "  --from T0, --to T1  time window, inclusive: 2026-03-02T06:15 (UTC) or seconds\n"
     "                      since 1970; events outside are not drawn\n"
     "  --magnitude MIN,MAX magnitude range, inclusive; events outside are not drawn\n"
     "The events shown are counted on stdout (\"events: 1234 of 3000 events shown\").\n\n"
     "Ctrl+C stops a solve cleanly. Exit code 0 on success, 1 when there is nothing\n"
     "to draw, the model is invalid or a layer fails, 2 on bad usage or unreadable input.\n",
     run_render});

}  // namespace
}  // namespace adit::cli
