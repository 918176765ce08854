#include "render/document_loading.h"

#include "core/document/document_model.h"
#include "core/mesh/excavation_builder.h"
#include "core/model/model_file.h"
#include "core/plugins/importer_candidates.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "render/dataset_import.h"
#include "render/level_plans.h"

#include <adit/error.h>
#include <adit/mesher.h>

#include <algorithm>
#include <filesystem>

namespace adit::render {

ImportedData import_file(const core::PluginRegistry& registry, const std::string& path,
                         const std::string& importer_id, Progress& progress, const ParamValues* params) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error("cannot read '" + path + "'");
  return core::read_with_first_accepting(
      core::importer_candidates(registry, importer_id, path), path, [&](const core::ComponentEntry& entry) {
        std::shared_ptr<Importer> importer = registry.create<Importer>(entry.id);
        ParamValues values = core::default_values(entry.parameters);
        if (params)
          for (const auto& [name, value] : params->all()) values.set(name, value);
        return core::call_plugin(entry.id, [&] { return importer->read(path, values, progress); });
      });
}

TriangleSurface merge_surfaces(const std::vector<TriangleSurface>& surfaces, const std::string& name) {
  TriangleSurface merged;
  merged.name = name;
  for (const TriangleSurface& s : surfaces) {
    const std::uint32_t offset = static_cast<std::uint32_t>(merged.vertices.size());
    merged.vertices.insert(merged.vertices.end(), s.vertices.begin(), s.vertices.end());
    for (Triangle t : s.triangles) merged.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  if (surfaces.size() == 1) {
    merged.layer = surfaces[0].layer;
    merged.point_fields = surfaces[0].point_fields;
    merged.cell_fields = surfaces[0].cell_fields;
  }
  return merged;
}

bool is_model_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".adit";
}

ModelContents read_model(const std::string& path, const core::PluginRegistry& registry, Progress& progress,
                         ModelErrors errors) {
  ModelContents contents;
  if (errors == ModelErrors::Refuse) {
    contents.model = core::load_model(path, {}, &contents.warnings);
  } else {
    core::ModelDiagnostics diagnostics;
    contents.model = core::load_model_listing_errors(path, {}, diagnostics);
    contents.warnings = std::move(diagnostics.warnings);
    contents.errors = std::move(diagnostics.errors);
  }
  const auto& excavations = contents.model.excavations;
  const core::MesherFactory meshers = [&registry](const std::string& id) -> std::shared_ptr<const Mesher> {
    return registry.create<Mesher>(id);
  };
  for (std::size_t i = 0; i < excavations.size(); ++i) {
    const core::ExcavationSpec& excavation = excavations[i];
    progress.report(double(i) / double(excavations.size()), "excavation " + excavation.name);
    progress.check();
    if (!excavation.surface.empty()) {
      try {
        const ImportedData data = import_file(registry, excavation.surface, excavation.importer, progress);
        if (data.surfaces.empty()) throw Error(excavation.surface + " holds no surface");
        contents.excavation_surfaces.push_back(merge_surfaces(data.surfaces, excavation.name));
      } catch (const Cancelled&) {
        throw;
      } catch (const std::exception& e) {
        const std::string message = "excavation '" + excavation.name + "': " + e.what();
        if (errors == ModelErrors::Refuse) throw Error(message);
        contents.errors.push_back(message);  // opens without its surface
        contents.excavation_surfaces.emplace_back();
      }
      continue;
    }
    try {
      contents.excavation_surfaces.push_back(
          core::call_plugin("mesher", [&] { return core::build_excavation(contents.model, excavation, meshers, progress); })
              .surface);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      // The model still opens; the opening shows as its polylines only.
      contents.warnings.push_back(std::string("cannot build the surface: ") + e.what());
      contents.excavation_surfaces.emplace_back();
    }
  }
  for (const core::DatasetSpec& dataset : contents.model.datasets) {
    progress.check();
    try {
      std::vector<std::string> notes;
      contents.dataset_contents.push_back(
          import_dataset(registry, dataset.file, dataset.importer, progress, &dataset.parameters, notes));
      for (const std::string& note : notes) contents.warnings.push_back("dataset '" + dataset.name + "': " + note);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      // The model still opens; the dataset shows empty.
      contents.warnings.push_back("dataset '" + dataset.name + "': " + e.what());
      contents.dataset_contents.emplace_back();
    }
  }
  for (const core::LevelPlanSpec& plan : contents.model.level_plans) {
    progress.check();
    try {
      const ImportedData drawing = import_file(registry, plan.drawing, plan.importer, progress);
      if (drawing.polylines.empty()) throw Error(plan.drawing + " holds no polylines");
      core::VisualLayerData layer = level_plan_layer(registry, plan);
      contents.level_plan_drawings.push_back(drawing.polylines);
      contents.level_plan_layers.push_back(std::move(layer));
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      // The model still opens, without that plan.
      contents.warnings.push_back("level plan '" + plan.name + "': " + e.what());
      contents.level_plan_drawings.emplace_back();
      contents.level_plan_layers.emplace_back();
    }
  }
  return contents;
}

void fill_document(const ModelContents& contents, core::Document& document) {
  std::size_t next = 0;
  core::ModelFileLoaders loaders;
  loaders.surface = [&](const core::ExcavationSpec& excavation) {
    // Called for the excavations that name a file, in model order.
    while (next < contents.model.excavations.size() && contents.model.excavations[next].surface.empty()) ++next;
    if (next >= contents.excavation_surfaces.size())
      throw Error("excavation '" + excavation.name + "' was not read");
    return contents.excavation_surfaces[next++];
  };
  std::size_t next_dataset = 0;
  loaders.dataset = [&](const core::DatasetSpec&) {
    core::DatasetData data;
    if (next_dataset < contents.dataset_contents.size()) {
      data = contents.dataset_contents[next_dataset];
    }
    ++next_dataset;
    return data;
  };
  core::load_into_document(contents.model, document, loaders);
  // Level plans: the drawing at its elevation and the plane beneath it. The
  // document keeps each entry (load_into_document), now with its two
  // entities, so it saves as one again; a plan whose drawing did not open
  // stays as it was read.
  core::DocumentSettings settings = document.settings();
  const std::size_t plans = std::min(settings.level_plans.size(), contents.level_plan_drawings.size());
  for (std::size_t i = 0; i < plans; ++i) {
    const std::vector<Polyline>& drawing = contents.level_plan_drawings[i];
    if (drawing.empty()) continue;
    core::DocumentLevelPlan& kept = settings.level_plans[i];
    const core::LevelPlanSpec& plan = kept.spec;
    const double lift = drawing_lift(drawing);
    kept.drawing = document.add(drawing_name(plan.name),
                                core::PolylineSetData{at_elevation(drawing, plan.elevation, lift)});
    kept.layer = document.add(plan.name, contents.level_plan_layers[i]);
    kept.opened_parameters = contents.level_plan_layers[i].parameters;
  }
  if (!settings.level_plans.empty()) document.set_settings(std::move(settings));
  // Recipe excavations: the mesh built from their parts.
  for (std::size_t i = 0; i < contents.model.excavations.size(); ++i) {
    const core::ExcavationSpec& spec = contents.model.excavations[i];
    if (!spec.surface.empty() || contents.excavation_surfaces[i].triangles.empty()) continue;
    const core::EntityId id = document.find_by_name(core::EntityKind::Excavation, spec.name);
    if (id == core::kNoEntity) continue;
    core::EntityData data = document.at(id).data;
    std::get<core::ExcavationData>(data).mesh = contents.excavation_surfaces[i];
    document.set_data(id, std::move(data));
  }
}

void open_model(const std::string& path, const core::PluginRegistry& registry,
                core::Document& document, Progress& progress, std::vector<std::string>* warnings) {
  const ModelContents contents = read_model(path, registry, progress);
  fill_document(contents, document);
  if (warnings) warnings->insert(warnings->end(), contents.warnings.begin(), contents.warnings.end());
}

std::vector<std::pair<std::string, core::EntityData>> entities_from_import(
    const std::string& path, const std::string& importer_id, const ImportedData& data) {
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<std::pair<std::string, core::EntityData>> entities;
  if (!data.surfaces.empty()) {
    core::ExcavationData excavation;
    excavation.surface_file = std::filesystem::absolute(path).string();
    excavation.importer = importer_id;
    excavation.mesh = merge_surfaces(data.surfaces, stem);
    entities.emplace_back(stem, std::move(excavation));
  }
  if (!data.polylines.empty()) entities.emplace_back(stem + " polylines", core::PolylineSetData{data.polylines});
  if (!data.point_sets.empty()) {
    core::DatasetData dataset;
    dataset.source_file = std::filesystem::absolute(path).string();
    dataset.importer = importer_id;
    dataset.point_sets = data.point_sets;
    entities.emplace_back(stem + " points", std::move(dataset));
  }
  return entities;
}

}  // namespace adit::render
