// The visualizer contract: on a small synthetic dataset (a grid with stress,
// displacement, strength factor and an opening; a wall surface with fields;
// a point set) the default build returns valid render geometry (indices in
// range, finite positions, per-vertex arrays of the right size), the same
// twice; empty input, unknown field names and a one-point grid give a clean
// adit::Error or valid geometry, never a crash, a hang or another exception.
// Every build runs in a child process (run_isolated).
#include "core/conformance/battery.h"
#include "core/conformance/isolated_call.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/visualizer.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace adit::core::conformance {
namespace {

constexpr int kBuildTimeoutSeconds = 30;  // the dataset has a few hundred points

// Stress whose principal axes turn around a vertical opening at the grid's
// centre (a Kirsch-like pattern), so every display has something to show.
VisualInput synthetic_input() {
  VisualInput input;
  Grid3D g;
  g.name = "battery";
  g.dims = {9, 8, 7};
  g.origin = {5.0e5, 7.0e6, -400};  // mine coordinates
  g.spacing = {2, 2.5, 3};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  Field disp{"displacement", FieldKind::Vector, "m", {}};
  Field factor{"strength_factor", FieldKind::Scalar, "", {}};
  const Vec3 centre = g.origin + Vec3{8, 8.75, 9};
  g.mask.assign(g.point_count(), 0);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const Vec3 d = g.point(i, j, k) - centre;
        const double r2 = std::max(d.x * d.x + d.y * d.y, 1.0), a2 = 9.0;
        const double c = d.x * d.x / r2 - d.y * d.y / r2, s = 2 * d.x * d.y / r2;
        const double hoop = 20 * (1 + a2 / r2), radial = 20 * (1 - a2 / r2);
        stress.values.insert(stress.values.end(), {0.5 * (hoop + radial) - 0.5 * (hoop - radial) * c,
                                                   0.5 * (hoop + radial) + 0.5 * (hoop - radial) * c, 25 + 0.1 * d.z,
                                                   -0.5 * (hoop - radial) * s, 0.2, 0.1});
        disp.values.insert(disp.values.end(), {1e-3 * d.x / r2, 1e-3 * d.y / r2, -1e-4});
        factor.values.push_back(1 + std::sqrt(r2) / 10);
        if (r2 < a2 && std::abs(d.z) < 5) g.mask[g.index(i, j, k)] = 1;
      }
  g.fields.set(stress);
  g.fields.set(disp);
  g.fields.set(factor);
  input.grids.push_back(g);

  // The opening's wall: an octahedron, counter-clockwise seen from the rock.
  TriangleSurface wall;
  wall.name = "opening";
  wall.layer = "excavations";
  const double r = 3;
  wall.vertices = {centre + Vec3{r, 0, 0}, centre + Vec3{-r, 0, 0}, centre + Vec3{0, r, 0},
                   centre + Vec3{0, -r, 0}, centre + Vec3{0, 0, r}, centre + Vec3{0, 0, -r}};
  wall.triangles = {{0, 4, 2}, {2, 4, 1}, {1, 4, 3}, {3, 4, 0}, {0, 2, 5}, {2, 1, 5}, {1, 3, 5}, {3, 0, 5}};
  Field wall_stress{"stress", FieldKind::SymTensor, "MPa", {}};
  Field wall_factor{"strength_factor", FieldKind::Scalar, "", {}};
  for (std::size_t v = 0; v < wall.vertices.size(); ++v) {
    wall_stress.values.insert(wall_stress.values.end(), {40.0 + v, 10, 25, 1, 0, 0});
    wall_factor.values.push_back(0.8 + 0.1 * v);
  }
  wall.point_fields.set(wall_stress);
  wall.point_fields.set(wall_factor);
  wall.cell_fields.set({"area_id", FieldKind::Scalar, "", std::vector<double>(wall.triangles.size(), 1.0)});
  input.surfaces.push_back(wall);

  PointSet events;
  events.name = "events";
  events.positions = {centre + Vec3{4, 0, 0}, centre + Vec3{0, 5, 1}, centre + Vec3{-6, -2, 2}};
  events.attributes.set({"magnitude", FieldKind::Scalar, "", {0.5, 1.2, -0.3}});
  input.point_sets.push_back(events);
  return input;
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string mesh_problem(const RenderMesh& m, std::size_t per_cell, const std::string& what) {
  const std::size_t n = m.positions.size();
  if (m.indices.size() % per_cell != 0)
    return what + ": " + std::to_string(m.indices.size()) + " indices, not a multiple of " + std::to_string(per_cell);
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= n) return what + ": index " + std::to_string(m.indices[i]) + " of " + std::to_string(n) + " points";
  if (!m.normals.empty() && m.normals.size() != n) return what + ": normals are not one per point";
  if (!m.scalars.empty() && m.scalars.size() != n) return what + ": scalars are not one per point";
  for (std::size_t v = 0; v < n; ++v)
    if (!finite(m.positions[v])) return what + ": point " + std::to_string(v) + " is not finite";
  for (std::size_t v = 0; v < m.normals.size(); ++v)
    if (!finite(m.normals[v])) return what + ": normal " + std::to_string(v) + " is not finite";
  if (!(m.opacity >= 0 && m.opacity <= 1)) return what + ": opacity outside [0, 1]";
  return {};
}

std::string geometry_problem(const RenderGeometry& g) {
  for (std::size_t n = 0; n < g.triangle_meshes.size(); ++n)
    if (auto p = mesh_problem(g.triangle_meshes[n], 3, "triangle mesh " + std::to_string(n)); !p.empty()) return p;
  for (std::size_t n = 0; n < g.line_sets.size(); ++n)
    if (auto p = mesh_problem(g.line_sets[n], 2, "line set " + std::to_string(n)); !p.empty()) return p;
  for (std::size_t n = 0; n < g.glyph_sets.size(); ++n) {
    const GlyphSet& s = g.glyph_sets[n];
    if (auto p = mesh_problem(s.shape, 3, "glyph shape " + std::to_string(n)); !p.empty()) return p;
    for (std::size_t i = 0; i < s.instances.size(); ++i) {
      const GlyphInstance& gi = s.instances[i];
      if (!finite(gi.origin) || !finite(gi.axes[0]) || !finite(gi.axes[1]) || !finite(gi.axes[2]))
        return "glyph set " + std::to_string(n) + ": instance " + std::to_string(i) + " is not finite";
    }
  }
  if (!std::isfinite(g.scalar_min) || !std::isfinite(g.scalar_max)) return "the scalar range is not finite";
  return {};
}

// FNV-1a over every number, for "the same twice".
class Fingerprint {
 public:
  template <class T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 1099511628211ull;
  }
  void add(const RenderMesh& m) {
    add(m.positions.size());
    for (const Vec3& v : m.positions) add(v.x), add(v.y), add(v.z);
    for (const Vec3& v : m.normals) add(v.x), add(v.y), add(v.z);
    for (float s : m.scalars) add(s);
    for (auto i : m.indices) add(i);
    add(m.opacity);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

std::string fingerprint(const RenderGeometry& g) {
  Fingerprint f;
  for (const RenderMesh& m : g.triangle_meshes) f.add(m);
  for (const RenderMesh& m : g.line_sets) f.add(m);
  for (const GlyphSet& s : g.glyph_sets) {
    f.add(s.shape);
    for (const GlyphInstance& i : s.instances)
      for (const Vec3& v : {i.origin, i.axes[0], i.axes[1], i.axes[2]}) f.add(v.x), f.add(v.y), f.add(v.z);
  }
  return std::to_string(f.value());
}

std::size_t element_count(const RenderGeometry& g) {
  std::size_t n = 0;
  for (const RenderMesh& m : g.triangle_meshes) n += m.indices.size() / 3;
  for (const RenderMesh& m : g.line_sets) n += m.indices.size() / 2;
  for (const GlyphSet& s : g.glyph_sets) n += s.instances.size();
  return n;
}

// A build's outcome across the process boundary: 'G' valid geometry (then
// element count and fingerprint), 'P' invalid geometry, 'E' adit::Error,
// 'C' Cancelled, 'X' another exception; then the detail.
std::string build_once(const Visualizer& v, const VisualInput& input, const ParamValues& params, Progress& progress) {
  try {
    const RenderGeometry g = v.build(input, params, progress);
    const std::string problem = geometry_problem(g);
    if (!problem.empty()) return "P" + problem;
    return "G" + std::to_string(element_count(g)) + " " + fingerprint(g);
  } catch (const Cancelled& e) {
    return std::string("C") + e.what();
  } catch (const Error& e) {
    return std::string("E") + e.what();
  } catch (const std::exception& e) {
    return std::string("X") + e.what();
  }
}

class CancelledProgress final : public Progress {
 public:
  void report(double, const std::string&) override {}
  bool cancelled() const override { return true; }
};

class VisualizerBattery {
 public:
  VisualizerBattery(std::shared_ptr<Visualizer> v, Report& report)
      : visualizer_(std::move(v)), report_(report), params_(default_values(visualizer_->parameters())) {}

  void run() {
    const VisualInput input = synthetic_input();
    std::string first;
    if (isolated(input, params_, false, "visualizer: default build on the synthetic dataset gives valid geometry", first) &&
        first[0] == 'G') {
      if (first.substr(1, first.find(' ') - 1) == "0")
        report_.note("the default build on the synthetic dataset drew nothing");
      std::string second;
      if (isolated(input, params_, false, "visualizer: the same input builds the same geometry", second, true))
        report_.expect(second == first, "visualizer: the same input builds the same geometry",
                       "the second build differs (" + first.substr(1) + " vs " + second.substr(1) + ")");
    }
    expect_clean(VisualInput{}, params_, "visualizer: empty input gives adit::Error or valid geometry");
    VisualInput tiny = input;
    Grid3D& g = tiny.grids.front();
    g.dims = {1, 1, 1};
    for (Field& f : g.fields.fields) f.values.resize(f.components());
    g.mask.assign(1, 0);
    expect_clean(tiny, params_, "visualizer: a one-point grid gives adit::Error or valid geometry");
    for (const ParamDesc& d : visualizer_->parameters()) {
      if (d.type != ParamType::Text || d.name.find("field") == std::string::npos) continue;
      ParamValues wrong = params_;
      wrong.set(d.name, std::string("no_such_field_9f3"));
      expect_clean(input, wrong, "visualizer: " + d.name + "=no_such_field gives adit::Error or valid geometry");
    }
    std::string cancelled;
    const std::string check = "visualizer: a cancelled build stops with Cancelled or finishes validly";
    if (isolated(input, params_, true, check, cancelled, true))
      report_.expect(cancelled[0] == 'C' || cancelled[0] == 'G', check, describe(cancelled));
  }

 private:
  static std::string describe(const std::string& outcome) {
    switch (outcome[0]) {
      case 'P': return "invalid geometry: " + outcome.substr(1);
      case 'X': return "a non-Adit exception: " + outcome.substr(1);
      case 'E': return "adit::Error: " + outcome.substr(1);
      case 'C': return "cancelled";
      default: return "geometry";
    }
  }

  // Runs one build in a child; records a failure if it crashed, hung or
  // (unless quiet) did not give valid geometry.
  bool isolated(const VisualInput& input, const ParamValues& params, bool cancel, const std::string& check,
                std::string& outcome, bool quiet = false) {
    IsolatedOutcome o = run_isolated(
        [&] {
          SilentProgress silent;
          CancelledProgress stop;
          return build_once(*visualizer_, input, params, cancel ? static_cast<Progress&>(stop) : silent);
        },
        kBuildTimeoutSeconds);
    if (o.status != IsolatedOutcome::Status::Finished || o.text.empty()) {
      report_.fail(check, "the visualizer " + (o.text.empty() ? std::string("returned nothing") : o.text));
      return false;
    }
    outcome = o.text;
    if (!quiet) report_.expect(outcome[0] == 'G', check, describe(outcome));
    return true;
  }

  void expect_clean(const VisualInput& input, const ParamValues& params, const std::string& check) {
    std::string outcome;
    if (!isolated(input, params, false, check, outcome, true)) return;
    report_.expect(outcome[0] == 'G' || outcome[0] == 'E', check, describe(outcome));
  }

  std::shared_ptr<Visualizer> visualizer_;
  Report& report_;
  ParamValues params_;
};

void run_visualizer_battery(const ComponentFactory& make, const BatteryContext&, Report& report) {
  VisualizerBattery(make_as<Visualizer>(make), report).run();
}

BatteryRegistration registration(Kind::Visualizer, "visualizer", run_visualizer_battery);

}  // namespace

// Referenced from the `adit` program so the linker keeps this file (and its
// registration) even where adit_core is not linked whole (see battery.h).
void link_visualizer_battery() {}

}  // namespace adit::core::conformance
