#include "skin_mesher.h"

#include "section_matching.h"

#include <adit/error.h>
#include <adit/meshing/polyline_tools.h>
#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>

namespace adit::skin {

using namespace adit::meshing;

namespace {

constexpr double kMaxTriangles = 5e6;
// Longest quad side over shortest keeping both triangles' aspect ratio
// (sqrt(3) L^2 / 4A) under 3: r + 1/r <= 2 sqrt(3) gives r <= 3.2; with a
// margin for skewed quads.
constexpr double kSideRatio = 2.5;

std::string label(const Polyline& line, std::size_t index) {
  return "section " + std::to_string(index + 1) + (line.name.empty() ? "" : " '" + line.name + "'");
}

Vec3 centroid(const std::vector<Vec3>& p) {
  Vec3 c;
  for (const Vec3& q : p) c = c + (1.0 / p.size()) * q;
  return c;
}

}  // namespace

std::string SkinMesher::description() const {
  return "Skins serial sections (two or more polylines, in order, all closed or all open): vertex "
         "k of each section joins vertex k of the next, two triangles per quad. Sections must have "
         "equal vertex counts and run the same way round, unless 'match_sections' is on: then each "
         "section is resampled to its predecessor's count, turned to its direction and its start "
         "vertex aligned automatically. Each edge is split to 'element_size' (equally in every "
         "section), and intermediate sections are interpolated where sections are farther apart "
         "than that. The first and last sections are left open for the facer. Triangles face "
         "outward (into rock) for closed sections; 'reverse' flips them.";
}

std::vector<ParamDesc> SkinMesher::parameters() const {
  return {real_param("element_size", 2.0, "m", "Target edge length of the triangles.", 1e-6, 1e6),
          boolean_param("match_sections", false,
                        "Resample sections to their neighbour's vertex count and align start and direction."),
          boolean_param("reverse", false, "Reverse the triangles.")};
}

TriangleSurface SkinMesher::mesh(const std::vector<Polyline>& inputs, const ParamValues& given,
                                 Progress& progress) const {
  const ParameterReader params(*this, given);
  const double h = params.real("element_size");
  if (!(h > 0) || !std::isfinite(h)) throw Error("skin: element_size must be positive");
  if (inputs.size() < 2) throw Error("skin: needs at least two sections, got " + std::to_string(inputs.size()));
  const bool closed = inputs[0].closed;
  std::vector<Vec3> all;
  std::vector<std::vector<Vec3>> sections;
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    if (inputs[s].closed != closed) {
      throw Error("skin: " + label(inputs[s], s) + " is " + (inputs[s].closed ? "closed" : "open") + " but " +
                  label(inputs[0], 0) + " is not");
    }
    sections.push_back(cleaned_points(inputs[s], 0, "skin " + label(inputs[s], s)));
    all.insert(all.end(), sections.back().begin(), sections.back().end());
  }
  const double size = extent(all);
  if (!(size > 0)) throw Error("skin: the sections have no extent");
  for (std::size_t s = 0; s < sections.size(); ++s) {
    sections[s] = cleaned_points(inputs[s], 1e-9 * size, "skin " + label(inputs[s], s));
    const std::size_t need = closed ? 3 : 2;
    if (sections[s].size() < need) {
      throw Error("skin: " + label(inputs[s], s) + " needs at least " + std::to_string(need) + " distinct points");
    }
    if (closed && !(norm(newell_normal(sections[s])) > 1e-9 * size * size)) {
      throw Error("skin: " + label(inputs[s], s) + " encloses no area");
    }
  }

  const bool match = params.boolean("match_sections");
  for (std::size_t s = 1; s < sections.size(); ++s) {
    if (match) {
      sections[s] = match_to(sections[s - 1], sections[s], closed);
      continue;
    }
    if (sections[s].size() != sections[s - 1].size()) {
      throw Error("skin: " + label(inputs[s - 1], s - 1) + " has " + std::to_string(sections[s - 1].size()) +
                  " vertices but " + label(inputs[s], s) + " has " + std::to_string(sections[s].size()) +
                  "; give them equal counts or turn on match_sections");
    }
    if (!same_direction(sections[s - 1], sections[s], closed)) {
      throw Error("skin: " + label(inputs[s], s) + " runs the opposite way to " + label(inputs[s - 1], s - 1) +
                  "; reverse one of them or turn on match_sections");
    }
  }

  // Split edge j of every section into the same number of parts.
  const std::size_t m = sections[0].size();
  const std::size_t edges = closed ? m : m - 1;
  std::vector<int> parts(edges, 1);
  for (const auto& sec : sections) {
    for (std::size_t j = 0; j < edges; ++j) {
      const double len = norm(sec[(j + 1) % m] - sec[j]);
      parts[j] = std::max(parts[j], static_cast<int>(std::min(1e6, std::ceil(len / h - 1e-9))));
    }
  }
  double ring_size = closed ? 0 : 1;
  for (int k : parts) ring_size += k;
  std::vector<std::vector<Vec3>> dense;
  for (const auto& sec : sections) {
    std::vector<Vec3> ring;
    for (std::size_t j = 0; j < edges; ++j) {
      const Vec3 a = sec[j], b = sec[(j + 1) % m];
      for (int k = 0; k < parts[j]; ++k) ring.push_back(a + (static_cast<double>(k) / parts[j]) * (b - a));
    }
    if (!closed) ring.push_back(sec.back());
    dense.push_back(std::move(ring));
  }

  // Intermediate sections where adjacent ones are far apart.
  std::vector<std::vector<Vec3>> rings{dense[0]};
  double triangles = 0;
  for (std::size_t s = 1; s < dense.size(); ++s) {
    progress.check();
    progress.report(static_cast<double>(s) / dense.size(), "skinning");
    const auto &a = dense[s - 1], &b = dense[s];
    double gap = 0;
    for (std::size_t k = 0; k < a.size(); ++k) gap += norm(b[k] - a[k]) / a.size();
    // About h apart, but never more than kSideRatio times the shortest
    // ring edge, so quads stay within the aspect-ratio bound where a
    // section is finely divided (a tapering skin's narrow end).
    double shortest_a, shortest_b, longest;
    segment_range(a, closed, shortest_a, longest);
    segment_range(b, closed, shortest_b, longest);
    const double finest = std::min(shortest_a, shortest_b);
    const int steps = std::max({1, static_cast<int>(std::lround(gap / h)),
                                static_cast<int>(std::min(1e6, std::ceil(gap / (kSideRatio * finest))))});
    triangles += 2.0 * ring_size * steps;
    if (triangles > kMaxTriangles) throw Error("skin: element_size is too small (millions of triangles)");
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      std::vector<Vec3> ring(a.size());
      for (std::size_t k = 0; k < a.size(); ++k) ring[k] = a[k] + t * (b[k] - a[k]);
      rings.push_back(std::move(ring));
    }
  }
  bool flip = params.boolean("reverse");
  if (closed && dot(newell_normal(sections.front()), centroid(sections[1]) - centroid(sections[0])) < 0) flip = !flip;
  TriangleSurface surface = tile_rings(rings, closed, flip);
  surface.name = inputs[0].name;
  surface.layer = inputs[0].layer;
  return surface;
}

}  // namespace adit::skin
