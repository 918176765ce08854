#include "render/visual_layers.h"

#include "render/confidence_layers.h"

#include "render/colour_bars.h"

#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include <adit/viz/stored_scalar.h>

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace adit::render {
namespace {

bool same(const core::VisualLayerData& a, const core::VisualLayerData& b) {
  return a.plugin == b.plugin && a.parameters.all() == b.parameters.all();
}

// The visualizer contours over a range given as "min" / "max" text
// parameters (empty: automatic), and the layer leaves both automatic.
bool range_is_automatic(const ParamValues& values, const std::vector<ParamDesc>& descs) {
  for (const char* name : {"min", "max"}) {
    auto desc = std::find_if(descs.begin(), descs.end(), [&](const ParamDesc& d) { return d.name == name; });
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
  if (const auto* text = std::get_if<std::string>(&params.all().at("mode")); !text || *text != "bands") return 0;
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
  if (spec.plugin.empty()) throw Error("layer '" + text + "': expected PLUGIN or PLUGIN:name=value,...");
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
  const std::vector<ParamDesc> descs = core::call_plugin(spec.plugin, [&] { return visualizer->parameters(); });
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
  if (orientation == "north-south") normal = {1, 0, 0};
  else if (orientation == "east-west") normal = {0, 1, 0};
  else if (orientation == "normal") normal = {real("normal_x", 0), real("normal_y", 0), real("normal_z", 1)};
  else if (orientation != "plan") return std::nullopt;
  const double length = norm(normal);
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  normal = (1.0 / length) * normal;

  // The grids read in place: the panel asks every frame, and copying them
  // (a 128^3 tensor grid is 100 MB) would cost more than the frame.
  std::vector<const Grid3D*> grids;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset))
    for (const Grid3D& grid : std::get<core::DatasetData>(document.at(id).data).grids) grids.push_back(&grid);
  const std::string wanted = text("grid", "");
  for (const Grid3D* each : grids) {
    const Grid3D& grid = *each;
    if (!wanted.empty() && grid.name != wanted) continue;
    if (grid.point_count() == 0) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p = grid.point((corner & 1) ? grid.dims[0] - 1 : 0, (corner & 2) ? grid.dims[1] - 1 : 0,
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

void VisualLayerBuilder::add_layers(Scene& scene, const core::Document& document,
                                    std::vector<std::string>& errors) {
  std::map<core::EntityId, Built> kept;
  // Layers wait quietly for data (a model opened before its analysis).
  bool no_data = true;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    no_data = no_data && data.surfaces.empty() && data.grids.empty() && data.point_sets.empty();
  }
  if (no_data) {
    inputs_changed();
    return;
  }
  if (std::vector<const void*> key = dataset_key(document); key != input_key_) {
    inputs_changed();
    input_key_ = std::move(key);
  }
  // Pass 1: every layer over its own range.
  std::vector<core::EntityId> shown;
  for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) {
    const core::Entity& entity = document.at(id);
    const auto& layer = std::get<core::VisualLayerData>(entity.data);
    auto cached = cache_.find(id);
    bool fresh = false;
    if (cached != cache_.end() && same(cached->second.data, layer)) {
      kept[id] = std::move(cached->second);
    } else {
      fresh = true;
      Built built;
      built.data = layer;
      try {
        const auto visualizer = registry_.create<Visualizer>(layer.plugin);
        built.follows_shared_range = range_is_automatic(
            layer.parameters, core::call_plugin(layer.plugin, [&] { return visualizer->parameters(); }));
        built.geometry = build_layer(document, layer, layer.parameters);
      } catch (const std::exception& e) {
        built.error = "layer '" + entity.name + "' (" + layer.plugin + "): " + e.what();
      }
      kept[id] = std::move(built);
    }
    const Built& built = kept[id];
    if (!built.error.empty()) {
      if (fresh) errors.push_back(built.error);  // once, not on every rebuild
      continue;
    }
    const RenderGeometry& g = built.geometry;
    // An empty result (a plane outside the grid) takes no part in the colours.
    if (!layer.visible || (g.triangle_meshes.empty() && g.line_sets.empty() && g.glyph_sets.empty())) continue;
    shown.push_back(id);
  }
  // The range each field spans over the scene (result walls included) and
  // every shown layer.
  std::vector<FieldRange> ranges = field_ranges(scene);
  // The final scene's layers as labels only (field, unit, bands, no
  // meshes), in its order, to pick each bar's intervals as it will.
  Scene labels;
  auto add_label = [&](bool scalars, const std::string& field, const std::string& unit, int bands, int fixed) {
    SceneLayer label;
    label.style.use_scalars = scalars;
    label.style.scalars.bands = bands;
    label.field = field;
    label.unit = unit;
    label.fixed_bands = fixed;
    labels.layers.push_back(std::move(label));
  };
  for (const SceneLayer& layer : scene.layers)
    add_label(layer.style.use_scalars, layer.field, layer.unit, layer.style.scalars.bands, layer.fixed_bands);
  for (core::EntityId id : shown) {
    const RenderGeometry& g = kept[id].geometry;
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
  // shared range, so its bands are exactly the bar's.
  for (core::EntityId id : shown) {
    const core::Entity& entity = document.at(id);
    const auto& layer = std::get<core::VisualLayerData>(entity.data);
    Built& built = kept[id];
    const RenderGeometry* geometry = &built.geometry;
    auto range = std::find_if(ranges.begin(), ranges.end(), [&](const FieldRange& r) {
      return r.field == built.geometry.scalar_name && r.unit == built.geometry.scalar_unit;
    });
    if (built.follows_shared_range && range != ranges.end() &&
        (range->min < built.geometry.scalar_min || range->max > built.geometry.scalar_max)) {
      const std::pair<float, float> wanted{range->min, range->max};
      if (built.shared_range != wanted) {
        built.shared.reset();
        built.shared_range = wanted;
        ParamValues over_range = layer.parameters;
        over_range.set("min", number_text(range->min));
        over_range.set("max", number_text(range->max));
        try {
          built.shared = build_layer(document, layer, over_range);
        } catch (const std::exception& e) {
          errors.push_back("layer '" + entity.name + "' (" + layer.plugin + "): " + e.what());
        }
      }
      if (built.shared) geometry = &*built.shared;
    }
    scene.add_geometry(*geometry, entity.name, bar_bands(layer.parameters));
  }
  cache_ = std::move(kept);
  share_colour_bars(scene);
}

RenderGeometry VisualLayerBuilder::build_layer(const core::Document& document, const core::VisualLayerData& layer,
                                               const ParamValues& parameters) {
  const auto visualizer = registry_.create<Visualizer>(layer.plugin);
  SilentProgress progress;
  const VisualInput& input = input_for(document, parameters);
  if (const auto* field = dynamic_cast<const FieldVisualizer*>(visualizer.get()); field && solution_ && !sweeping_)
    return core::call_plugin(layer.plugin, [&] { return field->build(input, *solution_, parameters, progress); });
  return core::call_plugin(layer.plugin, [&] { return visualizer->build(input, parameters, progress); });
}

const VisualInput& VisualLayerBuilder::input_for(const core::Document& document, const ParamValues& layer_parameters) {
  if (!input_) input_ = visual_input(document);
  // Only a layer that reads a grid (it has a "grid" parameter) gets its
  // field stored in the grids: storing sigma1 for a 128^3 grid takes about
  // 150 ms, wasted on a layer that draws the walls.
  if (layer_parameters.has("field") && layer_parameters.has("grid"))
    if (const auto* field = std::get_if<std::string>(&layer_parameters.all().at("field")))
      for (Grid3D& grid : input_->grids) viz::store_derived_scalar(grid.fields, *field, grid.point_count());
  return *input_;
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
