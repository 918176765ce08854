// A dataset file read into a document's dataset content, by whichever kind
// of importer it has: a DatasetImporter (SDK 2.2) gives grids, sensors and
// ray paths; a plain Importer surfaces and point sets; a ".vti" file with no
// importer named is read by the host's VTK reader as a grid.
#pragma once

#include "core/document/entity.h"
#include "core/plugins/plugin_registry.h"

#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit::render {

// Reads `path` with importer `importer_id` ("" = by extension) and its
// default parameters, or `params` over them; a DatasetImporter's warnings
// (skipped rows, NaN cells per column) are appended to `warnings`. Only the
// content members of the result are set (not source_file, importer,
// parameters). Plugin exceptions come back as adit::Error.
core::DatasetData import_dataset(const core::PluginRegistry& registry, const std::string& path,
                                 const std::string& importer_id, Progress& progress,
                                 const ParamValues* params, std::vector<std::string>& warnings);

}  // namespace adit::render
