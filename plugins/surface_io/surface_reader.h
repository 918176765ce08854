// Reads a surface file by its extension (.obj, .stl, .off), then applies the
// axis mapping and unit scale. What the plugin and `adit check` call.
#pragma once

#include <adit/viz/axis_mapping.h>

#include <adit/importer.h>

#include <string>
#include <vector>

namespace adit::surface_io {

const std::vector<std::string>& surface_extensions();

// Surfaces without a name in the file are named after the file's stem.
ImportedData read_surface_file(const std::string& path, const viz::AxisMapping& mapping,
                               Progress& progress);

}  // namespace adit::surface_io
