#include "core/mesh/excavation_builder.h"

#include "core/mesh/boundary_conform.h"
#include "core/mesh/surface_weld.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

#include <cmath>

namespace adit::core {

namespace {

// Where a facer's boundary counts as running along a built edge, in
// element sizes: wide enough for the chord sagitta of a resampled arch
// (h^2 / 8R, a quarter of h for R = h / 2), narrow against other edges.
constexpr double kConformTolerance = 0.25;

double facer_element_size(const RecipePart& part, const std::vector<Polyline>& boundaries) {
  if (part.parameters.has("element_size")) {
    const double h = part.parameters.real("element_size");
    if (h > 0) return h;
  }
  double total = 0;
  std::size_t segments = 0;
  for (const Polyline& p : boundaries) {
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const Vec3 d = p.points[(i + 1) % p.points.size()] - p.points[i];
      total += std::sqrt(dot(d, d));
      ++segments;
    }
  }
  return segments ? total / segments : 0.0;
}

}  // namespace

std::vector<Polyline> part_polylines(const Model& model, const RecipePart& part, const std::string& where) {
  std::vector<Polyline> out;
  for (const PartInput& input : part.inputs) {
    if (input.polyline) {
      out.push_back(*input.polyline);
      continue;
    }
    bool found = false;
    for (const PolylineSetSpec& set : model.polyline_sets) {
      if (set.name != input.polyline_set) continue;
      out.insert(out.end(), set.polylines.begin(), set.polylines.end());
      found = true;
      break;
    }
    if (!found) throw Error(where + ": no polyline set named '" + input.polyline_set + "'");
  }
  return out;
}

ExcavationMesh build_excavation(const Model& model, const ExcavationSpec& excavation, const MesherFactory& meshers,
                                Progress& progress) {
  ExcavationMesh result;
  const std::string name = "excavation '" + excavation.name + "'";
  if (excavation.recipe.empty()) throw Error(name + ": has no recipe to mesh");
  // Every part's polylines first: the weld tolerance follows the model size.
  std::vector<std::vector<Polyline>> inputs;
  std::vector<TriangleSurface> outline(1);
  for (std::size_t k = 0; k < excavation.recipe.size(); ++k) {
    const RecipePart& part = excavation.recipe[k];
    inputs.push_back(part_polylines(model, part, name + " part " + std::to_string(k + 1)));
    for (const Polyline& p : inputs.back()) outline[0].vertices.insert(outline[0].vertices.end(), p.points.begin(), p.points.end());
  }
  const double tolerance = weld_tolerance(model_size(outline));

  TriangleSurface built;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // each part's triangles in `built`
  for (std::size_t k = 0; k < excavation.recipe.size(); ++k) {
    const RecipePart& part = excavation.recipe[k];
    const std::string where = name + " part " + std::to_string(k + 1) +
                              (part.name.empty() ? "" : " '" + part.name + "'") + " (" + part.plugin + ")";
    progress.check();
    progress.report(static_cast<double>(k) / excavation.recipe.size(), "meshing " + excavation.name);
    std::vector<Polyline> lines = inputs[k];
    if (part.plugin == kFacerId && !built.triangles.empty()) {
      const double h = facer_element_size(part, lines);
      for (Polyline& line : lines) line = conform_boundary(line, built, kConformTolerance * h, h);
    }
    TriangleSurface surface;
    try {
      const std::shared_ptr<const Mesher> mesher = meshers(part.plugin);
      // call_plugin copies plugin exceptions into host-made ones.
      surface = call_plugin(part.plugin, [&] { return mesher->mesh(lines, part.parameters, progress); });
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(where + ": " + e.what());
    }
    for (const Triangle& t : surface.triangles) {
      for (std::uint32_t i : t) {
        if (i >= surface.vertices.size()) throw Error(where + ": the mesher returned a triangle with a bad node index");
      }
    }
    std::size_t merged = 0;
    const std::size_t before = built.triangles.size();
    built = weld_parts({built, surface}, tolerance, &merged);
    ranges.emplace_back(before, built.triangles.size());
    result.merged_nodes += merged;
  }
  result.split_triangles = repair_t_junctions(built, tolerance);
  std::vector<bool> reversed;
  result.flipped_triangles = orient_outward(built, &reversed);
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    std::size_t count = 0;
    for (std::size_t t = ranges[k].first; t < ranges[k].second; ++t) count += reversed[t];
    if (2 * count > ranges[k].second - ranges[k].first) {
      const RecipePart& part = excavation.recipe[k];
      result.notes.push_back("part " + std::to_string(k + 1) + (part.name.empty() ? "" : " '" + part.name + "'") +
                             " faced the opening and was reversed");
    }
  }
  built.name = excavation.name;
  built.layer = excavation.name;
  result.surface = std::move(built);
  progress.report(1.0, "meshed " + excavation.name);
  return result;
}

}  // namespace adit::core
