// model_to_json: Model -> version-1 JSON, in the key order of the docs,
// with paths relative to the model file's folder.
#include "core/model/model_file.h"
#include "core/model/param_json.h"

#include <filesystem>

namespace adit::core {
namespace {

namespace fs = std::filesystem;

const char* const kComponentKeys[6] = {"sxx", "syy", "szz", "sxy", "syz", "szx"};

std::string relative_path(const std::string& absolute, const std::string& base_dir) {
  fs::path p(absolute);
  if (p.is_relative() || base_dir.empty()) return p.generic_string();
  fs::path rel = p.lexically_relative(fs::path(base_dir).lexically_normal());
  return rel.empty() ? p.generic_string() : rel.generic_string();
}

ModelJson vec3(Vec3 v) { return ModelJson::array({v.x, v.y, v.z}); }

ModelJson components(const StressTensor& t) {
  ModelJson out = ModelJson::object();
  for (std::size_t i = 0; i < 6; ++i) out[kComponentKeys[i]] = t[i];
  return out;
}

ModelJson plugin_choice(const PluginChoice& choice) {
  ModelJson out = ModelJson::object();
  out["plugin"] = choice.plugin;
  if (!choice.parameters.all().empty()) out["parameters"] = params_to_json(choice.parameters);
  return out;
}

ModelJson material(const MaterialSpec& m, bool named) {
  ModelJson out = ModelJson::object();
  if (named) out["name"] = m.name;
  out["E"] = m.E;
  out["nu"] = m.nu;
  if (m.criterion) out["criterion"] = plugin_choice(*m.criterion);
  return out;
}

ModelJson polyline(const Polyline& line) {
  ModelJson out = ModelJson::object();
  if (!line.name.empty()) out["name"] = line.name;
  if (!line.layer.empty()) out["layer"] = line.layer;
  if (line.closed) out["closed"] = true;
  ModelJson points = ModelJson::array();
  for (Vec3 p : line.points) points.push_back(vec3(p));
  out["points"] = std::move(points);
  return out;
}

ModelJson field_stress(const FieldStressSpec& spec) {
  ModelJson out = ModelJson::object();
  if (spec.form == FieldStressSpec::Form::Components) {
    out = components(spec.components);
  } else {
    const char* names[3] = {"sigma1", "sigma2", "sigma3"};
    for (std::size_t i = 0; i < 3; ++i)
      out[names[i]] = {{"magnitude", spec.principal[i].magnitude},
                       {"trend", spec.principal[i].trend},
                       {"plunge", spec.principal[i].plunge}};
  }
  if (spec.gravity) {
    const GravitySpec& g = *spec.gravity;
    ModelJson gravity = ModelJson::object();
    gravity["reference_elevation"] = g.reference_elevation;
    if (g.form == GravitySpec::Form::Gradient) {
      gravity["gradient"] = components(g.gradient);
    } else {
      gravity["unit_weight"] = g.unit_weight;
      gravity["k"] = {g.k[0], g.k[1]};
      gravity["k_trend"] = g.k_trend;
    }
    out["gravity"] = std::move(gravity);
  }
  return out;
}

ModelJson excavation(const ExcavationSpec& e, const std::string& base_dir) {
  ModelJson out = ModelJson::object();
  out["name"] = e.name;
  if (!e.surface.empty()) out["surface"] = relative_path(e.surface, base_dir);
  if (!e.importer.empty()) out["importer"] = e.importer;
  if (e.surface.empty()) {
    ModelJson recipe = ModelJson::array();
    for (const RecipePart& part : e.recipe) {
      ModelJson p = ModelJson::object();
      if (!part.name.empty()) p["name"] = part.name;
      p["plugin"] = part.plugin;
      if (!part.parameters.all().empty()) p["parameters"] = params_to_json(part.parameters);
      ModelJson inputs = ModelJson::array();
      for (const PartInput& in : part.inputs) {
        if (in.boundary_of)
          inputs.push_back(ModelJson::object(
              {{"boundary_of", in.boundary_of->part}, {"end", boundary_end_name(in.boundary_of->end)}}));
        else
          inputs.push_back(in.polyline ? polyline(*in.polyline) : ModelJson(in.polyline_set));
      }
      p["inputs"] = std::move(inputs);
      recipe.push_back(std::move(p));
    }
    out["recipe"] = std::move(recipe);
  }
  return out;
}

}  // namespace

ModelJson model_to_json(const Model& model, const std::string& base_dir) {
  ModelJson out = ModelJson::object();
  out["format"] = kModelFormatName;
  out["version"] = kModelFormatVersion;
  out["units"] = {{"length", model.units.length}, {"stress", model.units.stress}};
  out["axes"] = {{"x", direction_name(model.axes.xyz[0])},
                 {"y", direction_name(model.axes.xyz[1])},
                 {"z", direction_name(model.axes.xyz[2])}};
  out["material"] = material(model.material, false);
  if (!model.materials.empty()) {
    ModelJson list = ModelJson::array();
    for (const MaterialSpec& m : model.materials) list.push_back(material(m, true));
    out["materials"] = std::move(list);
  }
  out["field_stress"] = field_stress(model.field_stress);
  if (!model.polyline_sets.empty()) {
    ModelJson list = ModelJson::array();
    for (const PolylineSetSpec& set : model.polyline_sets) {
      ModelJson lines = ModelJson::array();
      for (const Polyline& line : set.polylines) lines.push_back(polyline(line));
      list.push_back({{"name", set.name}, {"polylines", std::move(lines)}});
    }
    out["polyline_sets"] = std::move(list);
  }
  ModelJson excavations = ModelJson::array();
  for (const ExcavationSpec& e : model.excavations) excavations.push_back(excavation(e, base_dir));
  out["excavations"] = std::move(excavations);
  if (!model.grids.empty()) {
    ModelJson list = ModelJson::array();
    for (const GridSpec& g : model.grids)
      list.push_back({{"name", g.name},
                      {"origin", vec3(g.origin)},
                      {"size", vec3(g.size)},
                      {"cells", {g.cells[0], g.cells[1], g.cells[2]}}});
    out["grids"] = std::move(list);
  }
  if (!model.datasets.empty()) {
    ModelJson list = ModelJson::array();
    for (const DatasetSpec& d : model.datasets) {
      ModelJson entry = {{"name", d.name}, {"file", relative_path(d.file, base_dir)}};
      if (!d.importer.empty()) entry["importer"] = d.importer;
      if (!d.parameters.all().empty()) entry["parameters"] = params_to_json(d.parameters);
      list.push_back(std::move(entry));
    }
    out["datasets"] = std::move(list);
  }
  if (!model.level_plans.empty()) {
    ModelJson list = ModelJson::array();
    for (const LevelPlanSpec& plan : model.level_plans) {
      ModelJson entry = {{"name", plan.name}, {"drawing", relative_path(plan.drawing, base_dir)}};
      if (!plan.importer.empty()) entry["importer"] = plan.importer;
      entry["elevation"] = plan.elevation;
      entry["field"] = plan.field;
      if (!plan.grid.empty()) entry["grid"] = plan.grid;
      if (!plan.parameters.all().empty()) entry["parameters"] = params_to_json(plan.parameters);
      list.push_back(std::move(entry));
    }
    out["level_plans"] = std::move(list);
  }
  if (!model.visuals.empty()) {
    ModelJson list = ModelJson::array();
    for (const VisualSpec& v : model.visuals) {
      ModelJson entry = ModelJson::object();
      if (!v.name.empty()) entry["name"] = v.name;
      entry["plugin"] = v.plugin;
      if (!v.parameters.all().empty()) entry["parameters"] = params_to_json(v.parameters);
      entry["visible"] = v.visible;
      list.push_back(std::move(entry));
    }
    out["visuals"] = std::move(list);
  }
  ModelJson analysis = ModelJson::object();
  if (!model.analysis.solver.empty()) analysis["solver"] = model.analysis.solver;
  if (!model.analysis.parameters.all().empty())
    analysis["parameters"] = params_to_json(model.analysis.parameters);
  analysis["strength_factor"] = strength_factor_method_name(model.analysis.strength_factor);
  out["analysis"] = std::move(analysis);
  if (!model.plugins.empty()) {
    ModelJson plugins = ModelJson::object();
    for (const auto& [kind, id] : model.plugins) plugins[kind] = id;
    out["plugins"] = std::move(plugins);
  }
  return out;
}

}  // namespace adit::core
