#include "render/quality_colouring.h"

#include "meshcheck/triangle_shape.h"
#include "render/surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adit::render {
namespace {

constexpr const char* kQualityField = "quality";

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

}  // namespace

const char* quality_measure_name(QualityMeasure measure) {
  return measure == QualityMeasure::AspectRatio ? "aspect ratio" : "min angle";
}

ScalarMapping quality_mapping(QualityMeasure measure, double aspect_limit) {
  aspect_limit = std::max(aspect_limit, 1.0 + 1e-6);
  if (measure == QualityMeasure::AspectRatio)
    return {ColourMapId::CoolWarm, 1.0f, float(2.0 * aspect_limit - 1.0), 8};
  // Bands as wide as the limit angle, up to the equilateral 60 degrees (the
  // top band may reach past 60: the bar then ends at a whole band).
  const double width = core::min_angle_for_aspect_limit(aspect_limit);
  const int bands = std::clamp(int(std::ceil(60.0 / width - 1e-9)), 1, 60);
  return {ColourMapId::Inferno, 0.0f, float(width * bands), bands};
}

ColourBar quality_colour_bar(QualityMeasure measure, double aspect_limit) {
  const std::string limit = measure == QualityMeasure::AspectRatio
                                ? short_number(aspect_limit)
                                : short_number(core::min_angle_for_aspect_limit(aspect_limit));
  // The unit inside the brackets: "min angle (limit 16.8 deg)".
  const std::string unit = measure == QualityMeasure::AspectRatio ? "" : " deg";
  return {quality_mapping(measure, aspect_limit),
          std::string(quality_measure_name(measure)) + " (limit " + limit + unit + ")", ""};
}

std::vector<float> triangle_quality(const TriangleSurface& surface, QualityMeasure measure,
                                    double aspect_limit) {
  const ScalarMapping range = quality_mapping(measure, aspect_limit);
  const float worst = measure == QualityMeasure::AspectRatio ? range.max : range.min;
  std::vector<float> values;
  values.reserve(surface.triangles.size());
  const std::size_t n = surface.vertices.size();
  for (const Triangle& t : surface.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) {
      values.push_back(worst);
      continue;
    }
    const Vec3 p = surface.vertices[t[0]], q = surface.vertices[t[1]], r = surface.vertices[t[2]];
    if (!finite(p) || !finite(q) || !finite(r)) {
      values.push_back(worst);
      continue;
    }
    const double v = measure == QualityMeasure::AspectRatio ? core::triangle_aspect_ratio(p, q, r)
                                                            : core::triangle_min_angle_deg(p, q, r);
    // Infinite for degenerate triangles: clamp into float range.
    values.push_back(std::isfinite(v) ? float(std::min(v, 1e30)) : worst);
  }
  return values;
}

SceneLayer& add_quality_surface(Scene& scene, const TriangleSurface& surface, QualityMeasure measure,
                                double aspect_limit) {
  // A copy with only the measure as a cell field: surface_render_mesh gives
  // each triangle its own corners, so a cell value colours it flat.
  TriangleSurface rated;
  rated.name = surface.name;
  rated.vertices = surface.vertices;
  rated.triangles.reserve(surface.triangles.size());
  Field field{kQualityField, FieldKind::Scalar, "", {}};
  const std::vector<float> values = triangle_quality(surface, measure, aspect_limit);
  const std::size_t n = surface.vertices.size();
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const Triangle& tri = surface.triangles[t];
    // Nothing to draw without three real corners.
    if (tri[0] >= n || tri[1] >= n || tri[2] >= n) continue;
    if (!finite(surface.vertices[tri[0]]) || !finite(surface.vertices[tri[1]]) || !finite(surface.vertices[tri[2]]))
      continue;
    rated.triangles.push_back(tri);
    field.values.push_back(values[t]);
  }
  rated.cell_fields.set(field);
  SceneLayer& layer = scene.add_surface(rated, kQualityField);
  layer.style.scalars = quality_mapping(measure, aspect_limit);
  // Its fixed mapping keeps its own bar (quality_colour_bar), not a shared range.
  layer.field.clear();
  return layer;
}

}  // namespace adit::render
