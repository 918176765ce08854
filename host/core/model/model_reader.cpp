// model_from_json: version-1 JSON -> Model, every error with its key path.
#include "core/model/field_stress.h"
#include "core/model/json_reader.h"
#include "core/model/model_file.h"

#include <adit/component.h>
#include <adit/file_checks.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

namespace adit::core {
namespace {

namespace fs = std::filesystem;

const char* const kComponentKeys[6] = {"sxx", "syy", "szz", "sxy", "syz", "szx"};

struct ReadContext {
  std::string base_dir;
  bool require_files = true;
  ModelDiagnostics& diagnostics;
};

// Resolves a path written in the file against the model's folder; reports
// a missing file under `path` when files are required.
std::string resolve_file(ObjectReader& r, const std::string& key, const std::string& written,
                         const ReadContext& ctx) {
  if (written.empty()) {
    r.error(key, "must not be empty");
    return {};
  }
  fs::path p(written);
  if (p.is_relative() && !ctx.base_dir.empty()) p = fs::path(ctx.base_dir) / p;
  p = p.lexically_normal();
  if (ctx.require_files) {
    if (const std::optional<std::string> problem = not_a_data_file(p.string()))
      r.error(key, *problem + ": " + written);
  }
  return p.string();
}

// Names within one list must be unique: recipes and overrides refer to them.
void check_unique(ObjectReader& r, const std::string& name, std::set<std::string>& seen) {
  if (name.empty())
    r.error("name", "must not be empty");
  else if (!seen.insert(name).second)
    r.error("name", "'" + name + "' is used twice");
}

void read_units(ObjectReader& r, Units& units) {
  if (auto length = r.text("length", false)) {
    if (*length != "m") r.error("length", "must be \"m\" (got \"" + *length + "\")");
    units.length = *length;
  }
  if (auto stress = r.text("stress", false)) {
    if (*stress != "MPa") r.error("stress", "must be \"MPa\" (got \"" + *stress + "\")");
    units.stress = *stress;
  }
}

void read_axes(ObjectReader& r, Axes& axes) {
  const char* names[3] = {"x", "y", "z"};
  bool all_parsed = true;
  for (int i = 0; i < 3; ++i) {
    auto text = r.text(names[i], false);
    if (!text) continue;
    auto direction = parse_direction(*text);
    if (!direction) {
      r.error(names[i], "must be one of east, north, up, west, south, down (got \"" + *text +
                            "\")");
      all_parsed = false;
      continue;
    }
    axes.xyz[static_cast<std::size_t>(i)] = *direction;
  }
  if (all_parsed && !is_valid(axes))
    r.diagnostics().errors.push_back(
        (r.path().empty() ? std::string("axes") : r.path()) +
        ": x, y and z must each lie along a different one of east-west, north-south, "
        "up-down");
}

std::optional<PluginChoice> read_plugin_choice(const ModelJson& value, const std::string& path,
                                               ModelDiagnostics& diagnostics) {
  ObjectReader r(value, path, diagnostics);
  if (!r.ok()) return std::nullopt;
  PluginChoice choice;
  auto plugin = r.text("plugin", true);
  if (plugin && plugin->empty()) r.error("plugin", "must name a plugin");
  auto params = r.params("parameters");
  if (!plugin || !params) return std::nullopt;
  choice.plugin = *plugin;
  choice.parameters = *params;
  return choice;
}

void read_material(ObjectReader& r, MaterialSpec& material, bool named) {
  if (named) material.name = r.text("name", true).value_or("");
  if (auto E = r.number("E", true)) {
    if (!(*E > 0 && *E <= 1e7)) r.error("E", "must be in (0, 1e7] MPa");
    material.E = *E;
  }
  if (auto nu = r.number("nu", true)) {
    if (!(*nu >= 0 && *nu < 0.5)) r.error("nu", "must be in [0, 0.5)");
    material.nu = *nu;
  }
  if (const ModelJson* criterion = r.get("criterion"))
    material.criterion =
        read_plugin_choice(*criterion, key_path(r.path(), "criterion"), r.diagnostics());
}

// Each component within +-largest, in unit (MPa for stresses, MPa/m for gradients).
std::optional<StressTensor> read_components(ObjectReader& r, double largest, const std::string& unit) {
  StressTensor t{0, 0, 0, 0, 0, 0};
  bool good = true;
  for (int i = 0; i < 6; ++i) {
    if (!r.has(kComponentKeys[i])) {
      r.get(kComponentKeys[i]);
      continue;
    }
    auto v = r.number_in(kComponentKeys[i], false, -largest, largest, unit);
    if (v)
      t[static_cast<std::size_t>(i)] = *v;
    else
      good = false;
  }
  if (!good) return std::nullopt;
  return t;
}

void read_gravity(ObjectReader& r, GravitySpec& gravity) {
  gravity.reference_elevation = r.number("reference_elevation", false).value_or(0.0);
  const bool has_gradient = r.has("gradient"), has_weight = r.has("unit_weight");
  if (has_gradient == has_weight) {
    r.diagnostics().errors.push_back(r.path() +
                                     ": give either \"gradient\" or \"unit_weight\" (one of them)");
    r.get("gradient");
    r.get("unit_weight");
    r.get("k");
    r.get("k_trend");
    return;
  }
  if (has_gradient) {
    gravity.form = GravitySpec::Form::Gradient;
    ObjectReader g(*r.get("gradient"), key_path(r.path(), "gradient"), r.diagnostics());
    if (g.ok())
      if (auto t = read_components(g, 1.0, "MPa per m")) gravity.gradient = *t;
    return;
  }
  gravity.form = GravitySpec::Form::UnitWeight;
  if (auto w = r.number("unit_weight", true)) {
    if (!(*w > 0 && *w <= 1)) r.error("unit_weight", "must be in (0, 1] MPa per m (rock: about 0.027)");
    gravity.unit_weight = *w;
  }
  if (const ModelJson* k = r.get("k")) {
    bool good = k->is_array() && k->size() == 2;
    for (std::size_t i = 0; good && i < 2; ++i)
      good = (*k)[i].is_number() && (*k)[i].get<double>() >= 0 && (*k)[i].get<double>() <= 100;
    if (!good)
      r.error("k", "must be two horizontal-to-vertical ratios [k1, k2], each in [0, 100]");
    else
      gravity.k = {(*k)[0].get<double>(), (*k)[1].get<double>()};
  }
  gravity.k_trend = r.number("k_trend", false).value_or(0.0);
}

void read_field_stress(ObjectReader& r, FieldStressSpec& spec, const Axes& axes) {
  bool any_component = false, any_principal = false;
  for (const char* key : kComponentKeys) any_component |= r.has(key);
  for (const char* key : {"sigma1", "sigma2", "sigma3"}) any_principal |= r.has(key);
  const std::size_t errors_before = r.diagnostics().errors.size();
  if (any_component && any_principal) {
    r.diagnostics().errors.push_back(
        r.path() + ": give either sxx..szx or sigma1, sigma2, sigma3, not both");
  } else if (!any_component && !any_principal) {
    r.diagnostics().errors.push_back(
        r.path() + ": give the components sxx, syy, szz, sxy, syz, szx or the principal "
                   "stresses sigma1, sigma2, sigma3");
  }
  if (any_principal && !any_component) {
    spec.form = FieldStressSpec::Form::Principal;
    const char* names[3] = {"sigma1", "sigma2", "sigma3"};
    for (int i = 0; i < 3; ++i) {
      const ModelJson* v = r.get(names[i], true);
      if (!v) continue;
      ObjectReader p(*v, key_path(r.path(), names[i]), r.diagnostics());
      PrincipalStress& s = spec.principal[static_cast<std::size_t>(i)];
      s.magnitude = p.number_in("magnitude", true, -kLargestStress, kLargestStress, "MPa").value_or(0.0);
      s.trend = p.number("trend", true).value_or(0.0);
      if (auto plunge = p.number("plunge", true)) {
        if (*plunge < -90 || *plunge > 90) p.error("plunge", "must be in [-90, 90] degrees");
        s.plunge = *plunge;
      }
    }
    for (int i = 1; i < 3; ++i)
      if (spec.principal[static_cast<std::size_t>(i)].magnitude >
          spec.principal[static_cast<std::size_t>(i - 1)].magnitude)
        r.error(std::string(names[i]) + ".magnitude",
                std::string("must not exceed ") + names[i - 1] + ".magnitude");
  } else {
    spec.form = FieldStressSpec::Form::Components;
    if (auto t = read_components(r, kLargestStress, "MPa")) spec.components = *t;
    for (const char* key : {"sigma1", "sigma2", "sigma3"}) r.get(key);
  }
  if (const ModelJson* g = r.get("gravity")) {
    ObjectReader gr(*g, key_path(r.path(), "gravity"), r.diagnostics());
    if (gr.ok()) {
      GravitySpec gravity;
      read_gravity(gr, gravity);
      spec.gravity = gravity;
    }
  }
  // Direction and frame checks need an otherwise well-formed spec and axes.
  if (r.diagnostics().errors.size() == errors_before && is_valid(axes)) {
    try {
      to_field_stress(spec, axes);
    } catch (const Error& e) {
      r.diagnostics().errors.push_back(e.what());
    }
  }
}

void read_polyline_sets(const ModelJson& list, const std::string& path, Model& model,
                        ModelDiagnostics& diagnostics) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), diagnostics);
    if (!r.ok()) continue;
    PolylineSetSpec set;
    set.name = r.text("name", true).value_or("");
    if (r.has("name")) check_unique(r, set.name, names);
    if (const ModelJson* lines = r.list("polylines", true))
      for (std::size_t j = 0; j < lines->size(); ++j)
        if (auto line = read_polyline((*lines)[j], index_path(key_path(r.path(), "polylines"), j),
                                      diagnostics))
          set.polylines.push_back(*line);
    model.polyline_sets.push_back(std::move(set));
  }
}

// {"boundary_of": PART, "end": END}: PART must be an earlier part of the
// same excavation (the parts read so far), named once there.
std::optional<BoundaryRef> read_boundary_ref(const ModelJson& value, const std::string& path,
                                             const std::string& where, const ExcavationSpec& excavation,
                                             const std::set<std::string>& later_names,
                                             ModelDiagnostics& diagnostics) {
  ObjectReader r(value, path, diagnostics);
  const std::size_t errors_before = diagnostics.errors.size();
  BoundaryRef ref;
  ref.part = r.text("boundary_of", true).value_or("");
  if (const std::optional<std::string> end = r.text("end", false)) {
    if (const std::optional<BoundaryEnd> known = boundary_end_from_name(*end))
      ref.end = *known;
    else
      r.error("end", where + ": must be \"near\", \"far\" or \"all\", not '" + *end + "'");
  }
  if (r.has("boundary_of") && diagnostics.errors.size() == errors_before) {
    std::size_t earlier = 0;
    for (const RecipePart& part : excavation.recipe) earlier += part.name == ref.part;
    if (ref.part.empty())
      r.error("boundary_of", where + ": must name an earlier part");
    else if (earlier > 1)
      r.error("boundary_of", where + ": " + std::to_string(earlier) + " earlier parts are named '" + ref.part +
                                 "'; rename one");
    else if (earlier == 0 && later_names.count(ref.part))
      r.error("boundary_of", where + ": part '" + ref.part +
                                 "' comes later in the recipe; a boundary comes from a part before this one");
    else if (earlier == 0)
      r.error("boundary_of", where + ": no part named '" + ref.part + "' in the recipe");
  }
  if (diagnostics.errors.size() != errors_before) return std::nullopt;
  return ref;
}

void read_recipe(ObjectReader& r, const ModelJson& list, ExcavationSpec& excavation,
                 const Model& model) {
  const std::string path = key_path(r.path(), "recipe");
  if (list.empty()) r.error("recipe", "needs at least one part");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader pr(list[i], index_path(path, i), r.diagnostics());
    if (!pr.ok()) continue;
    RecipePart part;
    part.name = pr.text("name", false).value_or("");
    part.plugin = pr.text("plugin", true).value_or("");
    if (pr.has("plugin") && part.plugin.empty()) pr.error("plugin", "must name a mesher plugin");
    part.parameters = pr.params("parameters").value_or(ParamValues{});
    if (const ModelJson* inputs = pr.list("inputs", true)) {
      if (inputs->empty()) pr.error("inputs", "needs at least one polyline set or polyline");
      for (std::size_t j = 0; j < inputs->size(); ++j) {
        const std::string input_path = index_path(key_path(pr.path(), "inputs"), j);
        const ModelJson& input = (*inputs)[j];
        PartInput in;
        if (input.is_string()) {
          in.polyline_set = input.get<std::string>();
          bool known = false;
          for (const PolylineSetSpec& set : model.polyline_sets) known |= set.name == in.polyline_set;
          if (!known)
            r.diagnostics().errors.push_back(input_path + ": no polyline set named '" +
                                             in.polyline_set + "'");
        } else if (input.is_object() && input.contains("boundary_of")) {
          const std::string where = "excavation '" + excavation.name + "' part " + std::to_string(i + 1) +
                                    (part.name.empty() ? "" : " '" + part.name + "'");
          std::set<std::string> later_names;
          for (std::size_t k = i; k < list.size(); ++k)
            if (list[k].is_object() && list[k].contains("name") && list[k]["name"].is_string())
              later_names.insert(list[k]["name"].get<std::string>());
          in.boundary_of =
              read_boundary_ref(input, input_path, where, excavation, later_names, r.diagnostics());
          if (!in.boundary_of) continue;
        } else if (input.is_object()) {
          in.polyline = read_polyline(input, input_path, r.diagnostics());
          if (!in.polyline) continue;
        } else {
          r.diagnostics().errors.push_back(input_path +
                                           ": must be a polyline set name, a polyline {\"points\": ...} or "
                                           "{\"boundary_of\": PART, \"end\": \"near\"|\"far\"|\"all\"}");
          continue;
        }
        part.inputs.push_back(std::move(in));
      }
    }
    excavation.recipe.push_back(std::move(part));
  }
}

void read_excavations(const ModelJson& list, const std::string& path, Model& model,
                      const ReadContext& ctx) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), ctx.diagnostics);
    if (!r.ok()) continue;
    ExcavationSpec excavation;
    excavation.name = r.text("name", true).value_or("");
    if (r.has("name")) check_unique(r, excavation.name, names);
    const bool has_surface = r.has("surface"), has_recipe = r.has("recipe");
    if (has_surface == has_recipe)
      ctx.diagnostics.errors.push_back(r.path() +
                                       ": give either \"surface\" (a file) or \"recipe\"");
    if (has_surface)
      if (auto surface = r.text("surface", false))
        excavation.surface = resolve_file(r, "surface", *surface, ctx);
    excavation.importer = r.text("importer", false).value_or("");
    if (has_recipe)
      if (const ModelJson* recipe = r.list("recipe", false))
        read_recipe(r, *recipe, excavation, model);
    model.excavations.push_back(std::move(excavation));
  }
}

void read_grids(const ModelJson& list, const std::string& path, Model& model,
                ModelDiagnostics& diagnostics) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), diagnostics);
    if (!r.ok()) continue;
    GridSpec grid;
    grid.name = r.text("name", true).value_or("");
    if (r.has("name")) check_unique(r, grid.name, names);
    if (auto origin = r.vec3("origin", true)) grid.origin = *origin;
    const std::optional<Vec3> size = r.vec3("size", true);
    if (size) {
      if (!(size->x >= 0 && size->y >= 0 && size->z >= 0))
        r.error("size", "each extent must be >= 0 m");
      grid.size = *size;
    }
    bool cells_good = false;
    if (const ModelJson* cells = r.get("cells", true)) {
      cells_good = cells->is_array() && cells->size() == 3;
      for (std::size_t c = 0; cells_good && c < 3; ++c)
        cells_good = (*cells)[c].is_number() && (*cells)[c].get<double>() >= 0 &&
                     (*cells)[c].get<double>() <= 100000 &&
                     std::floor((*cells)[c].get<double>()) == (*cells)[c].get<double>();
      if (!cells_good) {
        r.error("cells", "must be three whole numbers [nx, ny, nz], each in [0, 100000]");
      } else {
        for (std::size_t c = 0; c < 3; ++c)
          grid.cells[c] = static_cast<int>((*cells)[c].get<double>());
        // Points, not cells, are allocated: keep them addressable and sane.
        const double points = (grid.cells[0] + 1.0) * (grid.cells[1] + 1.0) * (grid.cells[2] + 1.0);
        if (points > 1e9) r.error("cells", "too many grid points (more than 1e9)");
      }
    }
    if (size && cells_good) {
      // A flat axis (a plane or a line of points) has size 0 and 0 cells.
      const double extent[3] = {size->x, size->y, size->z};
      const char* axis[3] = {"x", "y", "z"};
      for (int c = 0; c < 3; ++c)
        if ((extent[c] == 0) != (grid.cells[static_cast<std::size_t>(c)] == 0))
          r.error("cells", std::string("along ") + axis[c] +
                               ": size 0 goes with 0 cells (a flat grid), a size > 0 with "
                               "1 or more cells");
    }
    model.grids.push_back(std::move(grid));
  }
}

void read_datasets(const ModelJson& list, const std::string& path, Model& model,
                   const ReadContext& ctx) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), ctx.diagnostics);
    if (!r.ok()) continue;
    DatasetSpec dataset;
    dataset.name = r.text("name", true).value_or("");
    if (r.has("name")) check_unique(r, dataset.name, names);
    if (auto file = r.text("file", true)) dataset.file = resolve_file(r, "file", *file, ctx);
    dataset.importer = r.text("importer", false).value_or("");
    dataset.parameters = r.params("parameters").value_or(ParamValues{});
    model.datasets.push_back(std::move(dataset));
  }
}

void read_level_plans(const ModelJson& list, const std::string& path, Model& model, const ReadContext& ctx) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), ctx.diagnostics);
    if (!r.ok()) continue;
    LevelPlanSpec plan;
    plan.name = r.text("name", true).value_or("");
    if (r.has("name")) check_unique(r, plan.name, names);
    if (auto file = r.text("drawing", true)) plan.drawing = resolve_file(r, "drawing", *file, ctx);
    plan.importer = r.text("importer", false).value_or("");
    plan.elevation = r.number_in("elevation", true, -1e9, 1e9, "m").value_or(0.0);
    plan.field = r.text("field", true).value_or("");
    if (r.has("field") && plan.field.empty()) r.error("field", "must name the scalar contoured beneath the plan");
    plan.grid = r.text("grid", false).value_or("");
    plan.parameters = r.params("parameters").value_or(ParamValues{});
    model.level_plans.push_back(std::move(plan));
  }
}

void read_visuals(const ModelJson& list, const std::string& path, Model& model,
                  ModelDiagnostics& diagnostics) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    ObjectReader r(list[i], index_path(path, i), diagnostics);
    if (!r.ok()) continue;
    VisualSpec visual;
    visual.name = r.text("name", false).value_or("");
    visual.plugin = r.text("plugin", true).value_or("");
    if (r.has("plugin") && visual.plugin.empty()) r.error("plugin", "must name a visualizer");
    visual.parameters = r.params("parameters").value_or(ParamValues{});
    visual.visible = r.boolean("visible", false).value_or(true);
    model.visuals.push_back(std::move(visual));
  }
}

void read_analysis(ObjectReader& r, AnalysisSpec& analysis) {
  analysis.solver = r.text("solver", false).value_or("");
  analysis.parameters = r.params("parameters").value_or(ParamValues{});
  if (auto method = r.text("strength_factor", false)) {
    if (*method == "stress_ratio")
      analysis.strength_factor = StrengthFactorMethod::StressRatio;
    else if (*method == "shear_ratio")
      analysis.strength_factor = StrengthFactorMethod::ShearRatio;
    else
      r.error("strength_factor", "must be \"stress_ratio\" or \"shear_ratio\" (got \"" +
                                     *method + "\")");
  }
}

void read_plugins(const ModelJson& value, Model& model, ModelDiagnostics& diagnostics) {
  if (!value.is_object()) {
    diagnostics.errors.push_back("plugins: must be an object {\"mesher\": \"plugin.id\", ...}");
    return;
  }
  std::set<std::string> kinds;
  for (Kind k : {Kind::Importer, Kind::Mesher, Kind::Solver, Kind::Interpolator,
                 Kind::Visualizer, Kind::FailureCriterion})
    kinds.insert(kind_name(k));
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string path = "plugins." + it.key();
    if (!kinds.count(it.key())) {
      diagnostics.errors.push_back(path + ": unknown interface (importer, mesher, solver, "
                                          "interpolator, visualizer, failure-criterion)");
    } else if (!it.value().is_string() || it.value().get<std::string>().empty()) {
      diagnostics.errors.push_back(path + ": must be a plugin id \"...\"");
    } else {
      model.plugins[it.key()] = it.value().get<std::string>();
    }
  }
}

template <class F>
void with_object(ObjectReader& root, const char* key, bool required, F read) {
  if (const ModelJson* v = root.get(key, required)) {
    ObjectReader r(*v, key, root.diagnostics());
    if (r.ok()) read(r);
  }
}

}  // namespace

Model model_from_json(const ModelJson& document, const std::string& base_dir,
                      bool require_files, ModelDiagnostics& diagnostics) {
  Model model;
  ReadContext ctx{base_dir, require_files, diagnostics};
  ObjectReader root(document, "", diagnostics);
  if (!root.ok()) return model;
  if (auto format = root.text("format", true); format && *format != kModelFormatName)
    root.error("format", std::string("must be \"") + kModelFormatName + "\"");
  if (auto version = root.integer("version", true); version && *version != kModelFormatVersion)
    root.error("version", "must be " + std::to_string(kModelFormatVersion) + " after migration");

  with_object(root, "units", false, [&](ObjectReader& r) { read_units(r, model.units); });
  with_object(root, "axes", false, [&](ObjectReader& r) { read_axes(r, model.axes); });
  with_object(root, "material", true,
              [&](ObjectReader& r) { read_material(r, model.material, false); });
  if (const ModelJson* list = root.list("materials", false)) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < list->size(); ++i) {
      ObjectReader r((*list)[i], index_path("materials", i), diagnostics);
      if (!r.ok()) continue;
      MaterialSpec material;
      read_material(r, material, true);
      if (r.has("name")) check_unique(r, material.name, names);
      model.materials.push_back(std::move(material));
    }
  }
  with_object(root, "field_stress", true,
              [&](ObjectReader& r) { read_field_stress(r, model.field_stress, model.axes); });
  if (const ModelJson* list = root.list("polyline_sets", false))
    read_polyline_sets(*list, "polyline_sets", model, diagnostics);
  if (const ModelJson* list = root.list("excavations", false))
    read_excavations(*list, "excavations", model, ctx);
  if (const ModelJson* list = root.list("grids", false))
    read_grids(*list, "grids", model, diagnostics);
  if (const ModelJson* list = root.list("datasets", false))
    read_datasets(*list, "datasets", model, ctx);
  if (const ModelJson* list = root.list("level_plans", false))
    read_level_plans(*list, "level_plans", model, ctx);
  if (const ModelJson* list = root.list("visuals", false))
    read_visuals(*list, "visuals", model, diagnostics);
  with_object(root, "analysis", false, [&](ObjectReader& r) { read_analysis(r, model.analysis); });
  if (const ModelJson* plugins = root.get("plugins")) read_plugins(*plugins, model, diagnostics);
  return model;
}

}  // namespace adit::core
