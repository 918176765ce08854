#include "render/confidence_layers.h"

#include "render/confidence_colours.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace adit::render {
namespace {

int saturation_step(double confidence) {
  if (std::isnan(confidence)) return 0;
  return static_cast<int>(std::lround(std::clamp(confidence, 0.0, 1.0) * kConfidenceSteps));
}

double confidence_at(const std::vector<const Grid3D*>& grids, const std::string& field, Vec3 point) {
  for (const Grid3D* grid : grids) {
    const Field* confidence = grid->fields.find(field);
    if (!confidence || confidence->values.size() != grid->point_count()) continue;
    const double c = mean_corner_confidence(*grid, *confidence, point);
    if (!std::isnan(c)) return c;
  }
  return 0.0;
}

Vec3 centre(const RenderMesh& mesh, const std::uint32_t* corners, int count) {
  Vec3 sum;
  for (int c = 0; c < count; ++c) sum = sum + mesh.positions[corners[c]];
  return (1.0 / count) * sum;
}

SceneLayer flat_layer(const SceneLayer& from, glm::vec3 colour) {
  SceneLayer layer;
  layer.name = from.name;
  layer.kind = from.kind;
  layer.visible = from.visible;
  layer.style = from.style;
  layer.style.use_scalars = false;
  layer.style.colour = colour;
  layer.style.lit = false;  // the colour is the reading: white stays white
  layer.field = from.field;  // for its legend (use_scalars off: no colour bar)
  layer.unit = from.unit;
  layer.mesh.opacity = from.mesh.opacity;
  return layer;
}

// Copies one primitive (3 or 2 corners) of `from` into `to`, unshared.
void append(const RenderMesh& from, const std::uint32_t* corners, int count, RenderMesh& to) {
  for (int c = 0; c < count; ++c) {
    to.indices.push_back(static_cast<std::uint32_t>(to.positions.size()));
    to.positions.push_back(from.positions[corners[c]]);
    if (from.normals.size() == from.positions.size()) to.normals.push_back(from.normals[corners[c]]);
  }
}

// The regrouped layers of one scalar layer.
std::vector<SceneLayer> recoloured(const SceneLayer& layer, const std::vector<const Grid3D*>& grids,
                                   const std::string& confidence_field) {
  const ScalarMapping& mapping = layer.style.scalars;
  const int bands = std::max(mapping.bands, 1);
  const double interval = (static_cast<double>(mapping.max) - mapping.min) / bands;
  const int corners = layer.kind == LayerKind::Triangles ? 3 : 2;
  std::map<std::pair<int, int>, SceneLayer> groups;  // (hue interval, saturation step)
  const RenderMesh& mesh = layer.mesh;
  for (std::size_t p = 0; p + corners <= mesh.indices.size(); p += corners) {
    const std::uint32_t* at = &mesh.indices[p];
    const double confidence = confidence_at(grids, confidence_field, centre(mesh, at, corners));
    const int step = saturation_step(confidence);
    int band = 0;
    if (corners == 3) {
      double value = 0;
      for (int c = 0; c < 3; ++c) value += mesh.scalars[at[c]];
      band = interval > 0 ? std::clamp(contour_interval(value / 3, mapping.min, interval), 0, bands - 1) : 0;
    }
    auto group = groups.find({band, step});
    if (group == groups.end()) {
      const double c = double(step) / kConfidenceSteps;
      const glm::vec3 colour = corners == 3 ? confidence_fill(band, c) : confidence_line(c);
      group = groups.emplace(std::make_pair(band, step), flat_layer(layer, colour)).first;
    }
    append(mesh, at, corners, group->second.mesh);
  }
  std::vector<SceneLayer> out;
  for (auto& [key, group] : groups) out.push_back(std::move(group));
  return out;
}

std::string text_or(const ParamValues& params, const std::string& name, const std::string& fallback) {
  if (!params.has(name)) return fallback;
  const auto* text = std::get_if<std::string>(&params.all().at(name));
  return text ? *text : fallback;
}

}  // namespace

void colour_by_confidence(Scene& scene, const std::string& layer_name, const std::vector<const Grid3D*>& grids,
                          const std::string& confidence_field) {
  std::vector<SceneLayer> layers;
  std::string field;
  ColourBar legend;
  for (SceneLayer& layer : scene.layers) {
    const bool ours = layer.name == layer_name && layer.style.use_scalars && !layer.field.empty() &&
                      layer.kind != LayerKind::Glyphs && layer.mesh.scalars.size() == layer.mesh.positions.size();
    if (!ours) {
      layers.push_back(std::move(layer));
      continue;
    }
    field = layer.field;
    if (layer.kind == LayerKind::Triangles && !legend.hue_confidence)
      legend = {layer.style.scalars, layer.field, layer.unit, true, confidence_field};
    for (SceneLayer& part : recoloured(layer, grids, confidence_field)) layers.push_back(std::move(part));
  }
  scene.layers = std::move(layers);
  if (field.empty()) return;
  const bool still_used = std::any_of(scene.layers.begin(), scene.layers.end(), [&](const SceneLayer& l) {
    return l.style.use_scalars && l.field == field;
  });
  if (!still_used)
    scene.colour_bars.erase(std::remove_if(scene.colour_bars.begin(), scene.colour_bars.end(),
                                           [&](const ColourBar& bar) { return bar.title == field; }),
                            scene.colour_bars.end());
  // The hues and saturations shown need their own legend, once per field.
  const bool listed = std::any_of(scene.colour_bars.begin(), scene.colour_bars.end(), [&](const ColourBar& bar) {
    return bar.hue_confidence && bar.title == legend.title;
  });
  if (legend.hue_confidence && !listed && legend.mapping.max > legend.mapping.min) scene.colour_bars.push_back(legend);
}

void colour_by_confidence(Scene& scene, const core::Document& document) {
  std::vector<const Grid3D*> grids;
  bool gathered = false;
  for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) {
    const core::Entity& entity = document.at(id);
    const auto& layer = std::get<core::VisualLayerData>(entity.data);
    if (!layer.visible || text_or(layer.parameters, "colouring", "") != "hsv_confidence") continue;
    if (!gathered) {
      for (core::EntityId d : document.ids(core::EntityKind::Dataset))
        for (const Grid3D& grid : std::get<core::DatasetData>(document.at(d).data).grids) grids.push_back(&grid);
      gathered = true;
    }
    colour_by_confidence(scene, entity.name, grids, text_or(layer.parameters, "confidence_field", "confidence"));
  }
}

}  // namespace adit::render
