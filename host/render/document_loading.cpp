#include "render/document_loading.h"

#include "core/document/document_model.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

#include <algorithm>
#include <filesystem>

namespace adit::render {

ImportedData import_file(const core::PluginRegistry& registry, const std::string& path,
                         const std::string& importer_id, Progress& progress) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error("cannot read '" + path + "'");
  const core::ComponentEntry* entry = nullptr;
  if (importer_id.empty()) {
    entry = &registry.importer_for_file(path);
  } else {
    entry = registry.find(importer_id);
    if (!entry || entry->kind != Kind::Importer) registry.create<Importer>(importer_id);  // throws
  }
  std::shared_ptr<Importer> importer = registry.create<Importer>(entry->id);
  const ParamValues params = core::default_values(entry->parameters);
  return core::call_plugin(entry->id, [&] { return importer->read(path, params, progress); });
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

void open_model(const std::string& path, const core::PluginRegistry& registry,
                core::Document& document, Progress& progress, std::vector<std::string>* warnings) {
  const core::Model model = core::load_model(path, {}, warnings);
  core::ModelFileLoaders loaders;
  loaders.surface = [&](const core::ExcavationSpec& excavation) {
    const ImportedData data = import_file(registry, excavation.surface, excavation.importer, progress);
    if (data.surfaces.empty())
      throw Error("excavation '" + excavation.name + "': " + excavation.surface + " holds no surface");
    return merge_surfaces(data.surfaces, excavation.name);
  };
  core::load_into_document(model, document, loaders);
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
