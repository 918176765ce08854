#include "render/document_scene.h"

#include "render/array_layers.h"
#include "render/colour_bars.h"
#include "render/shapes.h"
#include "render/surface_mesh.h"

#include "core/geometry/point_box.h"
#include "core/seismic/event_selection.h"

#include <algorithm>
#include <cmath>

namespace adit::render {
namespace {

// Distinct muted colours for excavations, so neighbouring openings differ.
glm::vec3 excavation_colour(std::size_t index) {
  static const glm::vec3 palette[] = {{0.78f, 0.74f, 0.68f}, {0.62f, 0.72f, 0.82f},
                                      {0.80f, 0.66f, 0.56f}, {0.66f, 0.78f, 0.66f},
                                      {0.76f, 0.68f, 0.80f}};
  return palette[index % (sizeof palette / sizeof palette[0])];
}

const Field* first_scalar(const TriangleSurface& surface) {
  for (const Field& f : surface.point_fields.fields)
    if (f.kind == FieldKind::Scalar && f.size() == surface.vertices.size()) return &f;
  for (const Field& f : surface.cell_fields.fields)
    if (f.kind == FieldKind::Scalar && f.size() == surface.triangles.size()) return &f;
  return nullptr;
}

glm::vec3 to_vec(Vec3 v) { return {float(v.x), float(v.y), float(v.z)}; }

}  // namespace

AxisFrame axis_frame(const adit::Axes& axes) {
  AxisFrame frame;
  frame.east = to_vec(adit::from_enu(axes, {1, 0, 0}));
  frame.north = to_vec(adit::from_enu(axes, {0, 1, 0}));
  frame.up = to_vec(adit::from_enu(axes, {0, 0, 1}));
  return frame;
}

bool has_result_walls(const core::Document& document) {
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    if (data.source_file.empty() && !data.surfaces.empty()) return true;
  }
  return false;
}

Scene scene_from_document(const core::Document& document, const SceneOptions& options) {
  Scene scene;
  const bool quality = options.quality.has_value();
  bool quality_shown = false;
  const bool result_walls = !quality && has_result_walls(document);
  scene.axes = axis_frame(document.settings().axes);
  std::size_t excavation_index = 0;
  for (core::EntityId id : document.ids()) {
    const core::Entity& entity = document.at(id);
    if (const auto* excavation = std::get_if<core::ExcavationData>(&entity.data)) {
      if (result_walls && !excavation->mesh.triangles.empty()) {
        ++excavation_index;
        continue;
      }
      const glm::vec3 colour = excavation_colour(excavation_index++);
      std::vector<const TriangleSurface*> surfaces;
      if (!excavation->mesh.triangles.empty()) {
        surfaces.push_back(&excavation->mesh);
      } else {
        // Not assembled yet: show its parts.
        for (core::EntityId part_id : excavation->parts)
          if (const core::Entity* part = document.find(part_id))
            if (const auto* data = std::get_if<core::SurfacePartData>(&part->data))
              if (!data->surface.triangles.empty()) surfaces.push_back(&data->surface);
      }
      for (const TriangleSurface* surface : surfaces) {
        if (quality) {
          SceneLayer& rated = add_quality_surface(scene, *surface, *options.quality, options.aspect_ratio_limit);
          rated.name = entity.name;
          rated.style.wireframe = options.wireframe;
          quality_shown = true;
          continue;
        }
        SceneLayer& layer = scene.add_surface(*surface);
        layer.name = entity.name;
        layer.style.colour = colour;
        layer.style.wireframe = options.wireframe;
      }
    } else if (const auto* lines = std::get_if<core::PolylineSetData>(&entity.data)) {
      if (!lines->polylines.empty()) scene.add_polylines(lines->polylines, entity.name);
    } else if (const auto* dataset = std::get_if<core::DatasetData>(&entity.data)) {
      const bool results = dataset->source_file.empty();
      for (const TriangleSurface& surface : dataset->surfaces) {
        if (results && (options.hide_result_walls || quality)) continue;
        const Field* field = results && surface.point_fields.find("sigma1") ? surface.point_fields.find("sigma1")
                                                                             : first_scalar(surface);
        SceneLayer& layer = scene.add_surface(surface, field ? field->name : "");
        layer.name = entity.name;
        layer.style.wireframe = options.wireframe;
        if (field && !field->values.empty()) {
          const auto [lo, hi] = std::minmax_element(field->values.begin(), field->values.end());
          layer.style.scalars = {options.colour_map, float(*lo),
                                 float(*hi > *lo ? *hi : *lo + 1.0), options.colour_bands};
          layer.value_min = float(*lo);
          layer.value_max = float(*hi);
        }
      }
      for (const PointSet& points : dataset->point_sets) {
        if (points.positions.empty()) continue;
        if (core::seismic::is_event_catalogue(points)) {
          scene.layers.push_back(event_glyphs(points, options.events.of(entity.name), entity.name).layer);
          continue;
        }
        SceneLayer layer;
        layer.name = entity.name;
        layer.kind = LayerKind::Glyphs;
        layer.glyphs.shape = surface_render_mesh(box_surface({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
        // Cubes about 1/200 of the cloud's extent.
        core::PointBox box;
        for (Vec3 p : points.positions) box.add(p);
        const double size = std::max(1e-3, box.diagonal() / 200.0);
        for (Vec3 p : points.positions)
          layer.glyphs.instances.push_back(
              {p, {Vec3{size, 0, 0}, Vec3{0, size, 0}, Vec3{0, 0, size}}, 0.0f});
        layer.style.use_scalars = false;
        layer.style.colour = {0.95f, 0.45f, 0.25f};
        scene.layers.push_back(std::move(layer));
      }
      for (const LabelledPoints& sensors : dataset->labelled_points)
        if (!sensors.positions.empty()) scene.layers.push_back(sensor_markers(sensors, entity.name));
      for (const SegmentSet& rays : dataset->segment_sets)
        if (!rays.starts.empty()) scene.layers.push_back(ray_lines(rays, entity.name));
    }
  }
  if (quality_shown) scene.colour_bars.push_back(quality_colour_bar(*options.quality, options.aspect_ratio_limit));
  share_colour_bars(scene);  // one range for every surface of a field
  return scene;
}

}  // namespace adit::render
