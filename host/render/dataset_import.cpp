#include "render/dataset_import.h"

#include "core/io/vtk_reader.h"
#include "core/plugins/importer_candidates.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "render/document_loading.h"

#include <adit/dataset_importer.h>
#include <adit/error.h>

#include <cctype>
#include <filesystem>
#include <memory>

namespace adit::render {
namespace {

bool is_vti_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".vti";
}

}  // namespace

core::DatasetData import_dataset(const core::PluginRegistry& registry, const std::string& path,
                                 const std::string& importer_id, Progress& progress,
                                 const ParamValues* params, std::vector<std::string>& warnings) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error("cannot read '" + path + "'");
  core::DatasetData dataset;
  if (importer_id.empty() && is_vti_file(path)) {
    // VTK image data, as adit solve and adit density or VTK's own writer
    // write it: the host's reader (ASCII, inline base64, raw or base64
    // appended data, zlib-compressed or not).
    dataset.grids.push_back(core::read_vti(path));
    return dataset;
  }
  // Several importers may read the extension (.csv): the first that accepts the file.
  return core::read_with_first_accepting(
      core::importer_candidates(registry, importer_id, path), path, [&](const core::ComponentEntry& entry) {
        core::DatasetData read_data;
        std::shared_ptr<Importer> importer = registry.create<Importer>(entry.id);
        if (const auto* full = dynamic_cast<const DatasetImporter*>(importer.get())) {
          ParamValues values = core::default_values(entry.parameters);
          if (params)
            for (const auto& [name, value] : params->all()) values.set(name, value);
          ImportedDataset read =
              core::call_plugin(entry.id, [&] { return full->read_dataset(path, values, progress); });
          read_data.grids = std::move(read.grids);
          read_data.labelled_points = std::move(read.labelled_points);
          read_data.segment_sets = std::move(read.segment_sets);
          warnings.insert(warnings.end(), read.warnings.begin(), read.warnings.end());
          return read_data;
        }
        ImportedData read = import_file(registry, path, entry.id, progress, params);
        read_data.surfaces = std::move(read.surfaces);
        read_data.point_sets = std::move(read.point_sets);
        // A plain importer's notes stay where they were: ImportedData::warnings
        // also carries notes such as the catalogue's column mapping, which `adit
        // import` prints and opening a model does not.
        return read_data;
      });
}

}  // namespace adit::render
