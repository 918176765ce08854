#include "core/mesh/excavation_builder.h"

#include "core/mesh/boundary_conform.h"
#include "core/mesh/boundary_loops.h"
#include "core/mesh/surface_weld.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

#include <algorithm>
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
      total += norm(d);
      ++segments;
    }
  }
  return segments ? total / segments : 0.0;
}

// One input's polylines: a set's, in order, or the inline one; none for
// a boundary reference (resolved while building, boundary_polylines).
std::vector<Polyline> input_polylines(const Model& model, const PartInput& input, const std::string& where) {
  if (input.boundary_of) return {};
  if (input.polyline) return {*input.polyline};
  for (const PolylineSetSpec& set : model.polyline_sets)
    if (set.name == input.polyline_set) return set.polylines;
  throw Error(where + ": no polyline set named '" + input.polyline_set + "'");
}

// The earlier part a boundary reference names: exactly one part before
// `part` has that name.
std::size_t boundary_source(const ExcavationSpec& excavation, std::size_t part, const BoundaryRef& ref,
                            const std::string& where) {
  const std::string key = where + ": \"boundary_of\": \"" + ref.part + "\"";
  std::size_t found = excavation.recipe.size(), count = 0;
  for (std::size_t k = 0; k < excavation.recipe.size(); ++k) {
    if (excavation.recipe[k].name != ref.part) continue;
    if (k >= part) {
      if (count == 0) throw Error(key + ": that part is not before this one (a boundary comes from an earlier part)");
      break;
    }
    found = k;
    ++count;
  }
  if (ref.part.empty() || count == 0) throw Error(key + ": no part of this name in the recipe");
  if (count > 1) throw Error(key + ": " + std::to_string(count) + " earlier parts have this name; rename one");
  return found;
}

// The loops a boundary reference picks from the earlier part's surface;
// `part_inputs` are the polylines that part was built from.
std::vector<Polyline> boundary_polylines(const TriangleSurface& part_surface, const std::vector<Polyline>& part_inputs,
                                         const BoundaryRef& ref, const std::string& where) {
  const std::string key = where + ": \"boundary_of\": \"" + ref.part + "\"";
  std::vector<Polyline> loops = open_boundary_loops(part_surface, key);
  if (loops.empty()) throw Error(key + ": that part has no open boundary (it is closed, or not built)");
  const std::string layer = part_inputs.empty() ? std::string() : part_inputs.front().layer;
  for (Polyline& loop : loops) {
    // Against the part's triangles: the facer's right-hand face then runs
    // each shared edge the other way and continues the part's orientation.
    std::reverse(loop.points.begin(), loop.points.end());
    loop.name = ref.part + " " + boundary_end_name(ref.end) + " boundary";
    loop.layer = layer;
  }
  if (ref.end == BoundaryEnd::All || part_inputs.empty() || part_inputs.front().points.empty()) return loops;
  const Vec3 from = centroid(part_inputs.front());
  std::size_t pick = 0;
  for (std::size_t k = 1; k < loops.size(); ++k) {
    const Vec3 a = centroid(loops[k]) - from, b = centroid(loops[pick]) - from;
    if (ref.end == BoundaryEnd::Near ? dot(a, a) < dot(b, b) : dot(a, a) > dot(b, b)) pick = k;
  }
  return {loops[pick]};
}

}  // namespace

ExcavationMesh build_excavation(const Model& model, const ExcavationSpec& excavation, const MesherFactory& meshers,
                                Progress& progress) {
  ExcavationMesh result;
  const std::string name = "excavation '" + excavation.name + "'";
  if (excavation.recipe.empty()) throw Error(name + ": has no recipe to mesh");
  // Every part's polylines first: the weld tolerance follows the model size.
  std::vector<std::vector<std::vector<Polyline>>> given;  // by part, by input
  std::vector<TriangleSurface> outline(1);
  for (std::size_t k = 0; k < excavation.recipe.size(); ++k) {
    const RecipePart& part = excavation.recipe[k];
    given.emplace_back();
    for (const PartInput& input : part.inputs) {
      given.back().push_back(input_polylines(model, input, name + " part " + std::to_string(k + 1)));
      for (const Polyline& p : given.back().back())
        outline[0].vertices.insert(outline[0].vertices.end(), p.points.begin(), p.points.end());
    }
  }
  const double tolerance = weld_tolerance(model_size(outline));

  TriangleSurface built;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // each part's triangles in `built`
  std::vector<std::vector<Polyline>> handed;                // each part's polylines as meshed
  for (std::size_t k = 0; k < excavation.recipe.size(); ++k) {
    const RecipePart& part = excavation.recipe[k];
    const std::string where = name + " part " + std::to_string(k + 1) +
                              (part.name.empty() ? "" : " '" + part.name + "'") + " (" + part.plugin + ")";
    progress.check();
    progress.report(static_cast<double>(k) / excavation.recipe.size(), "meshing " + excavation.name);
    std::vector<Polyline> drawn;
    for (const std::vector<Polyline>& lines : given[k]) drawn.insert(drawn.end(), lines.begin(), lines.end());
    const bool conform = part.plugin == kFacerId && !built.triangles.empty() && !drawn.empty();
    const double h = conform ? facer_element_size(part, drawn) : 0.0;
    std::vector<Polyline> lines;
    for (std::size_t j = 0; j < part.inputs.size(); ++j) {
      if (const std::optional<BoundaryRef>& ref = part.inputs[j].boundary_of) {
        // Its loops are the earlier part's nodes already: nothing to conform.
        const std::size_t earlier = boundary_source(excavation, k, *ref, where);
        TriangleSurface own;  // the earlier part's triangles as welded
        own.vertices = built.vertices;
        own.triangles.assign(built.triangles.begin() + ranges[earlier].first,
                             built.triangles.begin() + ranges[earlier].second);
        const std::vector<Polyline> loops = boundary_polylines(own, handed[earlier], *ref, where);
        lines.insert(lines.end(), loops.begin(), loops.end());
        continue;
      }
      for (const Polyline& line : given[k][j])
        lines.push_back(conform ? conform_boundary(line, built, kConformTolerance * h, h) : line);
    }
    handed.push_back(lines);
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
