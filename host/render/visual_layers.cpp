#include "render/visual_layers.h"

#include "render/confidence_layers.h"

#include "render/colour_bars.h"

#include <adit/viz/scalar_source.h>
#include <adit/viz/stored_scalar.h>
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

namespace adit::render {
namespace {

bool same(const core::VisualLayerData& a, const core::VisualLayerData& b) {
  return a.plugin == b.plugin && a.parameters.all() == b.parameters.all();
}

// The visualizer contours over a range given as "min" / "max" text
// parameters (empty: automatic), and the layer leaves both automatic.
bool range_is_automatic(const ParamValues& values, const std::vector<ParamDesc>& descs) {
  for (const char* name : {"min", "max"}) {
    auto desc = std::find_if(descs.begin(), descs.end(),
                             [&](const ParamDesc& d) { return d.name == name; });
    if (desc == descs.end() || desc->type != ParamType::Text) return false;
    if (!values.has(name)) continue;
    const auto* text = std::get_if<std::string>(&values.all().at(name));
    if (!text || !text->empty()) return false;
  }
  return true;
}

// Enough digits that the visualizer's range is the float range given.
std::string number_text(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(value));
  return text;
}

// The colour bar's interval count: the layer's own when it draws bands.
int bar_bands(const ParamValues& params) {
  // Only layers with a bands / smooth mode count intervals ('count' of an
  // isosurface is how many surfaces).
  if (!params.has("mode") || !params.has("count")) return 0;
  if (const auto* text = std::get_if<std::string>(&params.all().at("mode"));
      !text || *text != "bands")
    return 0;
  try {
    return static_cast<int>(params.integer("count"));
  } catch (const Error&) {
    return 0;
  }
}

// Where each dataset's arrays live: replaced data has new arrays.
std::vector<const void*> dataset_key(const core::Document& document) {
  std::vector<const void*> key;
  auto add_fields = [&](const FieldSet& fields) {
    for (const Field& f : fields.fields) key.push_back(f.values.data());
  };
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    key.push_back(&data);
    for (const TriangleSurface& s : data.surfaces) {
      key.push_back(s.vertices.data());
      add_fields(s.point_fields);
      add_fields(s.cell_fields);
    }
    for (const Grid3D& g : data.grids) add_fields(g.fields);
    for (const PointSet& p : data.point_sets) {
      key.push_back(p.positions.data());
      add_fields(p.attributes);
    }
  }
  return key;
}

// A model whose excavations are not analysed yet: no dataset carries wall
// stresses. Its layers may fail only for want of the results to come.
bool awaiting_analysis(const core::Document& document) {
  if (document.ids(core::EntityKind::Excavation).empty()) return false;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset))
    for (const TriangleSurface& s : std::get<core::DatasetData>(document.at(id).data).surfaces)
      if (viz::stress_field(s.point_fields) || viz::stress_field(s.cell_fields)) return false;
  return true;
}

}  // namespace

VisualInput visual_input(const core::Document& document) {
  VisualInput input;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    input.surfaces.insert(input.surfaces.end(), data.surfaces.begin(), data.surfaces.end());
    input.grids.insert(input.grids.end(), data.grids.begin(), data.grids.end());
    input.point_sets.insert(input.point_sets.end(), data.point_sets.begin(), data.point_sets.end());
  }
  return input;
}

LayerSpec parse_layer_spec(const std::string& text) {
  LayerSpec spec;
  const std::size_t colon = text.find(':');
  spec.plugin = text.substr(0, colon);
  if (spec.plugin.empty())
    throw Error("layer '" + text + "': expected PLUGIN or PLUGIN:name=value,...");
  if (colon == std::string::npos) return spec;
  const std::string rest = text.substr(colon + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    std::size_t comma = rest.find(',', start);
    if (comma == std::string::npos) comma = rest.size();
    const std::string piece = rest.substr(start, comma - start);
    if (piece.find('=') != std::string::npos) {
      spec.assignments.push_back(piece);
    } else if (!spec.assignments.empty()) {
      spec.assignments.back() += "," + piece;
    } else if (!piece.empty()) {
      throw Error("layer '" + text + "': '" + piece + "' is not name=value");
    }
    start = comma + 1;
  }
  return spec;
}

core::VisualLayerData layer_data(const core::PluginRegistry& registry, const LayerSpec& spec) {
  const auto visualizer = registry.create<Visualizer>(spec.plugin);
  const std::vector<ParamDesc> descs =
      core::call_plugin(spec.plugin, [&] { return visualizer->parameters(); });
  core::VisualLayerData data;
  data.plugin = spec.plugin;
  data.parameters = core::values_from_assignments(descs, spec.assignments);
  return data;
}

std::optional<std::pair<double, double>> plane_sweep_range(const core::Document& document,
                                                           const ParamValues& params) {
  auto text = [&](const char* name, const char* fallback) {
    if (!params.has(name)) return std::string(fallback);
    const auto* value = std::get_if<std::string>(&params.all().at(name));
    return value ? *value : std::string(fallback);
  };
  auto real = [&](const char* name, double fallback) {
    try {
      return params.has(name) ? params.real(name) : fallback;
    } catch (const Error&) {
      return fallback;
    }
  };
  const std::string orientation = text("orientation", "plan");
  Vec3 normal{0, 0, 1};
  if (orientation == "north-south")
    normal = {1, 0, 0};
  else if (orientation == "east-west")
    normal = {0, 1, 0};
  else if (orientation == "normal")
    normal = {real("normal_x", 0), real("normal_y", 0), real("normal_z", 1)};
  else if (orientation != "plan")
    return std::nullopt;
  const double length = norm(normal);
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  normal = (1.0 / length) * normal;

  // The grids read in place: the panel asks every frame, and copying them
  // (a 128^3 tensor grid is 100 MB) would cost more than the frame.
  std::vector<const Grid3D*> grids;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset))
    for (const Grid3D& grid : std::get<core::DatasetData>(document.at(id).data).grids)
      grids.push_back(&grid);
  const std::string wanted = text("grid", "");
  for (const Grid3D* each : grids) {
    const Grid3D& grid = *each;
    if (!wanted.empty() && grid.name != wanted) continue;
    if (grid.point_count() == 0) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p =
          grid.point((corner & 1) ? grid.dims[0] - 1 : 0, (corner & 2) ? grid.dims[1] - 1 : 0,
                     (corner & 4) ? grid.dims[2] - 1 : 0);
      lo = std::min(lo, dot(normal, p));
      hi = std::max(hi, dot(normal, p));
    }
    return std::make_pair(lo, hi);
  }
  return std::nullopt;
}

bool layers_draw_walls(const core::Document& document) {
  for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) {
    const auto& layer = std::get<core::VisualLayerData>(document.at(id).data);
    if (layer.visible && layer.plugin == "adit.visualizer.wall_contours") return true;
  }
  return false;
}

VisualLayerBuilder::~VisualLayerBuilder() {
  for (auto& [id, slot] : slots_) retire(slot);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  for (Retired& r : retired_) r.job->wait_until(give_up);
  // Jobs still running detach as their handles go (layer_build_job.h).
}

bool VisualLayerBuilder::same_request(const Request& a, const Request& b) {
  return same(a.data, b.data) && a.generation == b.generation && a.exact == b.exact &&
         a.range == b.range;
}

void VisualLayerBuilder::retire(Slot& slot) {
  if (slot.running) {
    slot.running->cancel();
    retired_.push_back({std::move(slot.running), std::move(slot.running_solution)});
  }
  slot.running.reset();
  slot.running_request.reset();
  slot.running_solution.reset();
  slot.waiting.reset();
}

bool VisualLayerBuilder::solution_in_use(const Solution* solution) const {
  if (!solution) return false;
  for (const auto& [id, slot] : slots_)
    if (slot.running && !slot.running->done() && slot.running_solution.get() == solution)
      return true;
  for (const Retired& r : retired_)
    if (!r.job->done() && r.solution.get() == solution) return true;
  return false;
}

void VisualLayerBuilder::ask(Slot& slot, const Request& want, const std::string& layer_name) {
  slot.name = layer_name;
  if (slot.running_request && same_request(*slot.running_request, want)) {
    slot.waiting.reset();  // the running one is wanted again: nothing after it
    return;
  }
  if (slot.shown && same_request(slot.shown->request, want)) {
    retire(slot);  // back to what is shown (a sweep returning): the running build is not needed
    return;
  }
  if (slot.running) {
    slot.waiting = want;  // the newest only: a sweep skips positions it cannot keep up with
    return;
  }
  start(slot, want);
}

void VisualLayerBuilder::start(Slot& slot, const Request& want) {
  const std::string& plugin = want.data.plugin;
  std::shared_ptr<const Visualizer> visualizer;
  std::shared_ptr<const VisualInput> input;
  try {
    visualizer = registry_.create<Visualizer>(plugin);
    input = input_for(*document_, want.data.parameters);
  } catch (const std::exception& e) {
    Built failed{want, {}, false};
    failed.outcome.error = slot.name + ": " + e.what();
    slot.shown = std::move(failed);
    return;
  }
  std::shared_ptr<const Solution> solution = want.exact ? solution_ : nullptr;
  // Everything the build uses is its own (by value or shared): it may
  // outlive this builder.
  LayerBuildJob::Build build = [visualizer, input, solution, plugin, params = want.data.parameters,
                                range = want.range](Progress& progress) {
    auto build_over = [&](const ParamValues& values) {
      if (const auto* field = dynamic_cast<const FieldVisualizer*>(visualizer.get());
          field && solution)
        return core::call_plugin(plugin,
                                 [&] { return field->build(*input, *solution, values, progress); });
      return core::call_plugin(plugin, [&] { return visualizer->build(*input, values, progress); });
    };
    LayerBuildOutcome outcome;
    outcome.follows_shared_range = range_is_automatic(
        params, core::call_plugin(plugin, [&] { return visualizer->parameters(); }));
    outcome.geometry = build_over(params);
    const RenderGeometry& own = outcome.geometry;
    if (range && outcome.follows_shared_range &&
        (range->first < own.scalar_min || range->second > own.scalar_max)) {
      outcome.shared_range = range;
      ParamValues over_range = params;
      over_range.set("min", number_text(range->first));
      over_range.set("max", number_text(range->second));
      try {
        outcome.shared = build_over(over_range);
      } catch (const Cancelled&) {
        throw;
      } catch (const std::exception& e) {
        outcome.shared_error = e.what();
      }
    }
    return outcome;
  };
  slot.running = std::make_unique<LayerBuildJob>(std::move(build), background_);
  slot.running_request = want;
  slot.running_solution = std::move(solution);
  slot.said_not_responding = false;
  slot.started_in = pass_;
  if (!background_) collect(slot);
}

void VisualLayerBuilder::settle(std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    bool running = false;
    for (auto& [id, slot] : slots_) {
      collect(slot);  // may start the build waiting behind
      // Only builds started by this add_layers are waited for: one that
      // hangs costs the caller its wait once, not on every rebuild.
      running = running || (slot.running && !slot.running->done() && slot.started_in == pass_);
    }
    if (!running || std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

void VisualLayerBuilder::collect(Slot& slot) {
  if (!slot.running || !slot.running->done()) return;
  Built built{*slot.running_request, slot.running->take(), false};
  slot.running.reset();
  slot.running_request.reset();
  slot.running_solution.reset();
  if (!built.outcome.error.empty()) built.outcome.error = slot.name + ": " + built.outcome.error;
  if (!built.outcome.shared_error.empty())
    built.outcome.shared_error = slot.name + ": " + built.outcome.shared_error;
  slot.shown = std::move(built);
  if (slot.waiting) {
    const Request next = std::move(*slot.waiting);
    slot.waiting.reset();
    start(slot, next);
  }
}

void VisualLayerBuilder::report(Built& built, std::vector<std::string>& errors) {
  if (built.reported) return;
  built.reported = true;  // once, not on every rebuild
  if (!built.outcome.error.empty()) errors.push_back(built.outcome.error);
  if (!built.outcome.shared_error.empty()) errors.push_back(built.outcome.shared_error);
}

VisualLayerBuilder::News VisualLayerBuilder::poll() {
  News news;
  retired_.erase(std::remove_if(retired_.begin(), retired_.end(),
                                [](const Retired& r) { return r.job->done(); }),
                 retired_.end());
  for (auto& [id, slot] : slots_) {
    if (!slot.running) continue;
    if (slot.running->done()) {
      news.finished = true;
    } else if (!slot.said_not_responding && slot.running->silent_for() >= silence_limit_) {
      slot.said_not_responding = true;
      news.not_responding.push_back(slot.name + ": not responding (no progress for " +
                                    std::to_string(slot.running->silent_for().count() / 1000) +
                                    " s in build); Abandon it in the Visuals panel");
    }
  }
  return news;
}

bool VisualLayerBuilder::building() const {
  for (const auto& [id, slot] : slots_)
    if (slot.running && (slot.running->done() || slot.running->silent_for() < patience_))
      return true;
  return false;
}

std::vector<std::string> VisualLayerBuilder::stuck_layers() const {
  std::vector<std::string> stuck;
  for (const auto& [id, slot] : slots_)
    if (slot.running && !slot.running->done() && slot.running->silent_for() >= patience_)
      stuck.push_back(slot.name);
  return stuck;
}

LayerBuildStatus VisualLayerBuilder::status(core::EntityId layer) const {
  LayerBuildStatus status;
  const auto found = slots_.find(layer);
  if (found == slots_.end() || !found->second.running) return status;
  const LayerBuildJob& job = *found->second.running;
  status.running = job.running_for();
  status.silent = job.silent_for();
  status.state = !job.done() && status.silent >= silence_limit_ ? LayerBuildState::NotResponding
                                                                : LayerBuildState::Building;
  return status;
}

std::string VisualLayerBuilder::abandon(core::EntityId layer) {
  const auto found = slots_.find(layer);
  if (found == slots_.end() || !found->second.running) return {};
  Slot& slot = found->second;
  const std::string message =
      slot.name + ": abandoned after " +
      std::to_string(slot.running->running_for().count() / 1000) +
      " s (its build did not return; it may keep a processor busy until Adit quits)";
  Built failed{*slot.running_request, {}, true};  // reported by the caller
  failed.outcome.error = message;
  retire(slot);
  slot.shown = std::move(failed);
  return message;
}

void VisualLayerBuilder::add_layers(Scene& scene, const core::Document& document,
                                    std::vector<std::string>& errors) {
  const auto deadline = std::chrono::steady_clock::now() + wait_;
  ++pass_;
  document_ = &document;
  struct Forget {
    const core::Document*& document;
    ~Forget() { document = nullptr; }
  } forget{document_};
  // Layers wait quietly for data (a model opened before its analysis).
  bool no_data = true;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    no_data = no_data && data.surfaces.empty() && data.grids.empty() && data.point_sets.empty();
  }
  const std::vector<core::EntityId> layer_ids = document.ids(core::EntityKind::VisualLayer);
  // Slots of layers removed (or of a document without data) go; their
  // builds are left to finish on their own.
  for (auto it = slots_.begin(); it != slots_.end();) {
    if (no_data || std::find(layer_ids.begin(), layer_ids.end(), it->first) == layer_ids.end()) {
      retire(it->second);
      it = slots_.erase(it);
    } else {
      ++it;
    }
  }
  if (no_data) {
    inputs_changed();
    return;
  }
  if (std::vector<const void*> key = dataset_key(document); key != input_key_) {
    inputs_changed();
    input_key_ = std::move(key);
  }
  const bool exact = solution_ && !sweeping_;
  // Before the analysis a layer that fails (walls coloured by stress with no
  // walls analysed yet) waits quietly, as layers do in a model without data;
  // it is built again, and its failure reported, once results come.
  const bool quiet_failures = awaiting_analysis(document);
  // Pass 1: every layer over its own range (or the last shared range it
  // was asked for, which a sweep keeps). Builds start together and are
  // waited for together.
  for (core::EntityId id : layer_ids) {
    const core::Entity& entity = document.at(id);
    const auto& layer = std::get<core::VisualLayerData>(entity.data);
    Slot& slot = slots_[id];
    collect(slot);
    ask(slot, Request{layer, generation_, exact, slot.range_hint},
        "layer '" + entity.name + "' (" + layer.plugin + ")");
  }
  settle(deadline);
  std::vector<core::EntityId> shown;
  for (core::EntityId id : layer_ids) {
    const auto& layer = std::get<core::VisualLayerData>(document.at(id).data);
    Slot& slot = slots_[id];
    if (!slot.shown) continue;  // its first build runs
    if (!quiet_failures) report(*slot.shown, errors);
    if (!slot.shown->outcome.error.empty()) continue;
    const RenderGeometry& g = slot.shown->outcome.geometry;
    // An empty result (a plane outside the grid) takes no part in the colours.
    if (!layer.visible ||
        (g.triangle_meshes.empty() && g.line_sets.empty() && g.glyph_sets.empty()))
      continue;
    shown.push_back(id);
  }
  // The range each field spans over the scene (result walls included) and
  // every shown layer.
  std::vector<FieldRange> ranges = field_ranges(scene);
  // The final scene's layers as labels only (field, unit, bands, no
  // meshes), in its order, to pick each bar's intervals as it will.
  Scene labels;
  auto add_label = [&](bool scalars, const std::string& field, const std::string& unit, int bands,
                       int fixed) {
    SceneLayer label;
    label.style.use_scalars = scalars;
    label.style.scalars.bands = bands;
    label.field = field;
    label.unit = unit;
    label.fixed_bands = fixed;
    labels.layers.push_back(std::move(label));
  };
  for (const SceneLayer& layer : scene.layers)
    add_label(layer.style.use_scalars, layer.field, layer.unit, layer.style.scalars.bands,
              layer.fixed_bands);
  for (core::EntityId id : shown) {
    const RenderGeometry& g = slots_[id].shown->outcome.geometry;
    if (g.scalar_name.empty()) continue;
    include_range(ranges, {g.scalar_name, g.scalar_unit, g.scalar_min, g.scalar_max});
    const int bands = bar_bands(std::get<core::VisualLayerData>(document.at(id).data).parameters);
    add_label(true, g.scalar_name, g.scalar_unit, bands, bands);
  }
  // Rounded as the bars will be (share_colour_bars), so the layers' bands
  // are the bar's.
  for (FieldRange& range : ranges)
    range = round_range(range, field_intervals(labels, range.field, range.unit));
  // Pass 2: a layer whose visualizer contours over a range it was given, and
  // whose range the user left automatic, is built again over its field's
  // shared range, so its bands are exactly the bar's. Until that build is
  // done the layer shows its last one over a shared range, or its own.
  auto shared_range_of = [&](const RenderGeometry& own) -> std::optional<std::pair<float, float>> {
    auto range = std::find_if(ranges.begin(), ranges.end(), [&](const FieldRange& r) {
      return r.field == own.scalar_name && r.unit == own.scalar_unit;
    });
    if (range == ranges.end() || !(range->min < own.scalar_min || range->max > own.scalar_max))
      return std::nullopt;
    return std::make_pair(range->min, range->max);
  };
  for (core::EntityId id : shown) {
    Slot& slot = slots_[id];
    if (!slot.shown->outcome.follows_shared_range) continue;
    const auto wanted = shared_range_of(slot.shown->outcome.geometry);
    if (!wanted || slot.shown->outcome.shared_range == wanted) continue;
    slot.range_hint = wanted;
    ask(slot,
        Request{std::get<core::VisualLayerData>(document.at(id).data), generation_, exact, wanted},
        slot.name);
  }
  settle(deadline);
  for (core::EntityId id : shown) {
    const core::Entity& entity = document.at(id);
    const auto& layer = std::get<core::VisualLayerData>(entity.data);
    Built& built = *slots_[id].shown;  // a build finished meanwhile may have replaced it
    if (!quiet_failures) report(built, errors);
    if (!built.outcome.error.empty()) continue;
    const bool wider =
        built.outcome.follows_shared_range && shared_range_of(built.outcome.geometry);
    const RenderGeometry& geometry =
        wider && built.outcome.shared ? *built.outcome.shared : built.outcome.geometry;
    scene.add_geometry(geometry, entity.name, bar_bands(layer.parameters));
  }
  share_colour_bars(scene);
}

std::shared_ptr<const VisualInput> VisualLayerBuilder::input_for(
    const core::Document& document, const ParamValues& layer_parameters) {
  if (!input_) input_ = std::make_shared<VisualInput>(visual_input(document));
  // Only a layer that reads a grid (it has a "grid" parameter) gets its
  // field stored in the grids: storing sigma1 for a 128^3 grid takes about
  // 150 ms, wasted on a layer that draws the walls.
  if (layer_parameters.has("field") && layer_parameters.has("grid"))
    if (const auto* field = std::get_if<std::string>(&layer_parameters.all().at("field"));
        field && input_fields_.insert(*field).second) {
      // A build that runs reads the copy it holds: write into a copy of our own.
      if (input_.use_count() > 1) input_ = std::make_shared<VisualInput>(*input_);
      for (Grid3D& grid : input_->grids)
        viz::store_derived_scalar(grid.fields, *field, grid.point_count());
    }
  return input_;
}

Scene scene_with_layers(const core::Document& document, VisualLayerBuilder& builder,
                        const SceneOptions& options, std::vector<std::string>& errors) {
  SceneOptions base = options;
  base.hide_result_walls = layers_draw_walls(document);
  Scene scene = scene_from_document(document, base);
  builder.add_layers(scene, document, errors);
  colour_by_confidence(scene, document);
  return scene;
}

}  // namespace adit::render
