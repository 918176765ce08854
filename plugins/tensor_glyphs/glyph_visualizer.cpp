#include "glyph_visualizer.h"

#include "glyph_shapes.h"

#include <adit/viz/grid_sampler.h>
#include <adit/parameter_reading.h>
#include <adit/viz/principal_stress.h>
#include <adit/viz/value_list.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::tensor_glyphs {
namespace {

// The smallest size an axis may shrink to, as a fraction of the glyph
// size, so a zero stress still gives a visible (not degenerate) glyph.
constexpr double kMinAxis = 0.02;

struct Sample {
  Vec3 position;
  std::size_t index;
};

std::vector<Sample> subsample(const Grid3D& g, int stride) {
  const viz::GridSampler sampler(g);  // validates dims and mask
  std::vector<Sample> samples;
  for (int k = 0; k < g.dims[2]; k += stride)
    for (int j = 0; j < g.dims[1]; j += stride)
      for (int i = 0; i < g.dims[0]; i += stride)
        if (!sampler.masked(i, j, k)) samples.push_back({g.point(i, j, k), g.index(i, j, k)});
  return samples;
}

const Field& field_of_kind(const Grid3D& g, const std::string& name, FieldKind kind) {
  const Field* f = g.fields.find(name);
  if (!f || f->kind != kind) {
    std::string list;
    for (const Field& h : g.fields.fields)
      if (h.kind == kind) list += (list.empty() ? "'" : ", '") + h.name + "'";
    throw Error("grid '" + g.name + "': no " + (kind == FieldKind::Vector ? "vector" : "tensor") + " field named '" +
                name + "' (available: " + (list.empty() ? std::string("none") : list) + ")");
  }
  if (f->values.size() != f->components() * g.point_count())
    throw Error("grid '" + g.name + "': field '" + name + "' does not have one value per grid point");
  return *f;
}

Vec3 unit_perpendicular(Vec3 v) {
  const Vec3 helper = std::abs(v.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 p = cross(helper, v);
  return (1.0 / std::sqrt(dot(p, p))) * p;
}

}  // namespace

std::string GlyphVisualizer::description() const {
  return "Glyphs on every n-th grid point: stress plates or elliptical arrows oriented by the principal "
         "stresses, or displacement arrows, scaled by magnitude.";
}

std::vector<ParamDesc> GlyphVisualizer::parameters() const {
  return {choice_param("mode", "plates", {"plates", "arrows", "displacement"},
                       "Stress plates, stress arrows with elliptical section, or displacement arrows."),
          text_param("field", "", "Tensor field (plates, arrows) or vector field (displacement); empty: "
                                  "'stress' or 'displacement'."),
          integer_param("stride", 0, 0, 1000, "Use every n-th grid point along each axis; 0: about 10 per axis."),
          real_param("size", 0, "m", "Length of the largest glyph; 0: 90% of the glyph spacing.", 0),
          text_param("grid", "", "Name of the grid result; empty: the first grid with points along x, y and z "
                                 "(the first grid when all are flat).")};
}

RenderGeometry GlyphVisualizer::build(const VisualInput& input, const ParamValues& params, Progress& progress) const {
  const ParameterReader param(*this, params);
  const Grid3D& grid = viz::select_volume_grid(input, param.text("grid"), "tensor glyphs", true);
  const std::string mode = param.choice("mode");
  const bool displacement = mode == "displacement";
  std::string name = param.text("field");
  if (name.empty()) name = displacement ? "displacement" : "stress";
  const Field& field = field_of_kind(grid, name, displacement ? FieldKind::Vector : FieldKind::SymTensor);

  long long stride = param.integer("stride");  // 0 to 1000, as described
  if (stride == 0) stride = std::max(1, *std::max_element(grid.dims.begin(), grid.dims.end()) / 10);
  double size = param.real("size");
  if (size < 0 || !std::isfinite(size)) throw Error("parameter 'size' must be positive");
  if (size == 0) size = 0.9 * stride * viz::smallest_spacing(grid);
  const std::vector<Sample> samples = subsample(grid, static_cast<int>(stride));

  GlyphSet set;
  set.shape = displacement ? single_arrow() : mode == "arrows" ? double_arrow() : unit_plate();
  RenderGeometry out;
  out.scalar_name = displacement ? name + ".magnitude" : "sigma1";
  out.scalar_unit = field.unit;
  if (displacement) {
    double largest = 0;
    for (const Sample& s : samples) {
      const double* u = &field.values[3 * s.index];
      largest = std::max(largest, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
    }
    for (const Sample& s : samples) {
      const double* u = &field.values[3 * s.index];
      const Vec3 v{u[0], u[1], u[2]};
      const double magnitude = std::sqrt(dot(v, v));
      if (!(magnitude > 0) || !std::isfinite(magnitude)) continue;
      const Vec3 along = (1.0 / magnitude) * v, side = unit_perpendicular(along);
      const double length = size * magnitude / largest;
      // Uniformly scaled arrows: thickness in proportion to length.
      set.instances.push_back({s.position, {length * along, 0.25 * length * side, 0.25 * length * cross(along, side)},
                               static_cast<float>(magnitude)});
    }
    out.scalar_min = 0;
    out.scalar_max = static_cast<float>(largest);
  } else {
    std::vector<viz::PrincipalStresses> principal;
    principal.reserve(samples.size());
    double largest = 0;
    for (std::size_t n = 0; n < samples.size(); ++n) {
      if (n % 4096 == 0) progress.check();
      const double* t = &field.values[6 * samples[n].index];
      principal.push_back(viz::principal_stresses({t[0], t[1], t[2], t[3], t[4], t[5]}));
      for (double s : principal.back().values) largest = std::max(largest, std::abs(s));
    }
    const bool plates = mode == "plates";
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t n = 0; n < samples.size(); ++n) {
      const auto& p = principal[n];
      if (!(largest > 0) || !std::isfinite(p.values[0])) continue;
      auto scaled = [&](int axis, double fraction) {
        return std::max(kMinAxis, fraction * std::abs(p.values[axis]) / largest) * size;
      };
      GlyphInstance g;
      g.origin = samples[n].position;
      if (plates) {
        g.axes = {scaled(0, 1.0) * p.axes[0], scaled(1, 1.0) * p.axes[1], kMinAxis * 2 * size * p.axes[2]};
      } else {
        g.axes = {scaled(0, 1.0) * p.axes[0], scaled(1, 0.3) * p.axes[1], scaled(2, 0.3) * p.axes[2]};
      }
      g.scalar = static_cast<float>(p.values[0]);
      lo = std::min(lo, g.scalar);
      hi = std::max(hi, g.scalar);
      set.instances.push_back(g);
    }
    if (lo <= hi) {
      out.scalar_min = lo;
      out.scalar_max = hi;
    }
  }
  out.glyph_sets.push_back(std::move(set));
  progress.report(1.0, "glyphs");
  return out;
}

}  // namespace adit::tensor_glyphs

ADIT_PLUGIN("adit.tensor_glyphs", "Stress and displacement glyphs", "1.0.0", "visualizer") {
  registrar.add<adit::tensor_glyphs::GlyphVisualizer>();
}
