#include "gui/interpolate_form.h"

#include "core/document/commands.h"
#include "core/interpolation/grid_interpolation.h"
#include "core/model/grid_text.h"
#include "core/plugins/parameter_parsing.h"
#include "gui/app.h"

#include <adit/error.h>
#include <adit/interpolator.h>

#include <algorithm>
#include <filesystem>
#include <memory>

namespace adit::gui {
namespace {

constexpr int kDefaultCells = 32;  // along the samples' longest side

const core::DatasetData* dataset_named(const core::Document& document, const std::string& name) {
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, name);
  return id == core::kNoEntity ? nullptr : &std::get<core::DatasetData>(document.at(id).data);
}

void add_scalars(const FieldSet& fields, std::vector<std::string>& names) {
  for (const Field& f : fields.fields)
    if (f.kind == FieldKind::Scalar && std::find(names.begin(), names.end(), f.name) == names.end())
      names.push_back(f.name);
}

std::string short_id(const std::string& id) {
  return id.substr(id.find_last_of('.') + 1);
}

// The plugin's defaults with the form's values over them; a name the plugin
// does not have is refused (a form filled for another plugin).
ParamValues plugin_values(const core::ComponentEntry& entry, const ParamValues& form) {
  ParamValues values = core::values_from_assignments(entry.parameters, {});
  for (const auto& [name, value] : form.all()) {
    if (!values.has(name)) {
      std::string known;
      for (const ParamDesc& d : entry.parameters) known += (known.empty() ? "" : ", ") + d.name;
      throw Error("'" + entry.id + "' has no parameter '" + name + "' (it has " +
                  (known.empty() ? "none" : known) + ")");
    }
    values.set(name, value);
  }
  return values;
}

// A cutting plane through the grid's centre, across its flat axis if it has one.
render::LayerSpec plane_showing(const Grid3D& grid, const std::string& field) {
  std::string orientation = "plan";
  if (grid.dims[2] > 1 && grid.dims[0] == 1) orientation = "north-south";
  if (grid.dims[2] > 1 && grid.dims[0] > 1 && grid.dims[1] == 1) orientation = "east-west";
  return {"adit.visualizer.cutting_plane",
          {"orientation=" + orientation, "positions=", "field=" + field, "grid=" + grid.name}};
}

bool shown_by_a_layer(const core::Document& document, const std::string& grid) {
  for (core::EntityId id : document.ids(core::EntityKind::VisualLayer)) {
    const auto& layer = std::get<core::VisualLayerData>(document.at(id).data);
    const auto it = layer.parameters.all().find("grid");
    if (it != layer.parameters.all().end() && std::get_if<std::string>(&it->second) &&
        std::get<std::string>(it->second) == grid)
      return true;
  }
  return false;
}

// The result as one undo step: the dataset added (or its earlier run
// replaced) and, when no layer shows its grid yet, a cutting plane on it.
void take_result(App& app, const std::string& name, const std::string& field, Grid3D grid) {
  core::DatasetData data;  // no source file: derived, not saved with the model
  const render::LayerSpec plane = plane_showing(grid, field);
  data.grids.push_back(std::move(grid));
  app.undo_stack.begin_macro("Interpolate " + name);
  try {
    const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, name);
    if (id == core::kNoEntity)
      app.undo_stack.push(std::make_unique<core::AddEntityCommand>(name, std::move(data)));
    else
      app.undo_stack.push(
          std::make_unique<core::SetEntityDataCommand>(id, std::move(data), "Interpolate"));
    if (!shown_by_a_layer(app.document, name)) app.add_visual_layer(plane);
  } catch (...) {
    app.undo_stack.end_macro();
    throw;
  }
  app.undo_stack.end_macro();
}

bool refuse(App& app, const std::string& reason) {
  app.interpolate.error = reason;
  app.log.error("interpolate: " + reason);
  return false;
}

}  // namespace

std::vector<std::string> interpolable_fields(const core::Document& document,
                                             const std::string& dataset) {
  std::vector<std::string> names;
  if (const core::DatasetData* data = dataset_named(document, dataset)) {
    for (const PointSet& points : data->point_sets) add_scalars(points.attributes, names);
    for (const Grid3D& grid : data->grids) add_scalars(grid.fields, names);
  }
  return names;
}

std::vector<std::string> interpolable_datasets(const core::Document& document) {
  std::vector<std::string> names;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const std::string& name = document.at(id).name;
    if (!interpolable_fields(document, name).empty()) names.push_back(name);
  }
  return names;
}

void open_interpolate_form(InterpolateForm& form, const core::Document& document,
                           const std::string& dataset) {
  form.open = true;
  form.from_csv = false;
  form.dataset = dataset;
  const std::vector<std::string> fields = interpolable_fields(document, dataset);
  if (std::find(fields.begin(), fields.end(), form.field) == fields.end())
    form.field = fields.empty() ? "" : fields.front();
  form.grid_set = false;
  form.result_name.clear();
  form.error.clear();
}

core::ScatteredSamples form_samples(const core::Document& document, const InterpolateForm& form) {
  if (form.field.empty()) throw Error("choose the field to interpolate");
  if (form.from_csv) {
    if (form.csv_path.empty()) throw Error("give the CSV file of the samples");
    return core::read_samples_csv(form.csv_path, form.field);
  }
  const core::DatasetData* data = dataset_named(document, form.dataset);
  if (!data) throw Error("the document has no dataset '" + form.dataset + "'");
  const std::string what = "dataset '" + form.dataset + "'";
  // The first point set or grid that holds the field.
  for (const PointSet& points : data->point_sets)
    for (const Field& f : points.attributes.fields)
      if (f.kind == FieldKind::Scalar && f.name == form.field)
        return core::samples_from_points(points, form.field, what);
  for (const Grid3D& grid : data->grids)
    for (const Field& f : grid.fields.fields)
      if (f.kind == FieldKind::Scalar && f.name == form.field)
        return core::samples_from_grid(grid, form.field, what);
  std::string known;
  for (const std::string& name : interpolable_fields(document, form.dataset))
    known += (known.empty() ? "" : ", ") + name;
  throw Error(what + " has no scalar '" + form.field + "' (it has " +
              (known.empty() ? "none" : known) + ")");
}

std::string interpolation_result_name(const InterpolateForm& form) {
  if (!form.result_name.empty()) return form.result_name;
  const std::string source =
      form.from_csv ? std::filesystem::path(form.csv_path).stem().string() : form.dataset;
  return source + " " + form.field + " (" + short_id(form.plugin) + ")";
}

bool start_interpolation(App& app, std::function<void()> done) {
  InterpolateForm& form = app.interpolate;
  form.error.clear();
  if (app.worker.busy())
    return refuse(app, "busy with " + app.worker.label() + " (wait or cancel it)");
  std::shared_ptr<const core::ScatteredSamples> samples;
  try {
    samples = std::make_shared<const core::ScatteredSamples>(form_samples(app.document, form));
  } catch (const std::exception& e) {
    return refuse(app, e.what());
  }
  if (form.plugin.empty()) {
    const std::vector<core::ComponentEntry> loaded = app.registry.components(Kind::Interpolator);
    if (loaded.empty()) return refuse(app, "no interpolator plugin is loaded (Plugins > List)");
    form.plugin = loaded.front().id;
  }
  const core::ComponentEntry* entry = app.registry.find(form.plugin);
  if (!entry || entry->kind != Kind::Interpolator)
    return refuse(app, "no interpolator plugin '" + form.plugin + "'");
  const std::string id = entry->id, field = form.field, name = interpolation_result_name(form);
  ParamValues params;
  core::GridSpec spec;
  std::shared_ptr<Interpolator> interpolator;
  try {
    params = plugin_values(*entry, form.parameters);
    if (!form.grid_set) {
      form.grid = core::grid_around(samples->points, kDefaultCells);
      form.grid_set = true;
    }
    // A typed grid passes the checks the --grid option makes.
    spec = core::parse_grid_box(core::grid_box_text(form.grid), name, true, "grid");
    interpolator = app.registry.create<Interpolator>(id);
  } catch (const std::exception& e) {
    return refuse(app, e.what());
  }
  auto result = std::make_shared<core::GridInterpolation>();
  const std::size_t count = samples->points.size();
  return app.worker.start(
      "Interpolating " + field + " with " + id,
      [=](Progress& progress) {
        *result =
            core::interpolate_onto_grid(*interpolator, id, *samples, params, spec, field, progress);
      },
      [&app, result, name, field, id, count, done = std::move(done)] {
        const Grid3D& grid = result->grid;
        app.log.info("interpolated '" + field + "' from " + std::to_string(count) +
                     " points with " + id + " (" + (result->exact ? "exact" : "not exact") +
                     ") onto " + std::to_string(grid.dims[0]) + " x " +
                     std::to_string(grid.dims[1]) + " x " + std::to_string(grid.dims[2]) +
                     " points: dataset '" + name + "'");
        take_result(app, name, field, std::move(result->grid));
        app.interpolate.last_result = name;
        if (done) done();
      });
}

}  // namespace adit::gui
