// Reads a DXF drawing into polylines (model coordinates, metres) and
// surfaces: what the plugin, the tests and the fuzz target call.
#pragma once

#include <adit/importer.h>
#include <adit/progress.h>

#include <string>
#include <string_view>

namespace adit::dxf {

struct DxfReadOptions {
  double chord_tolerance_m = 0.01;  // arcs, bulges, ellipses, splines: largest chord-to-curve distance
  std::string unit = "auto";        // "auto": from $INSUNITS (metres when absent); or m, mm, ft, ...
  std::string axes = "x y z";       // see <adit/viz/axis_mapping.h>
  int max_arc_segments = 1024;
  std::size_t max_points = 20000000;
};

ImportedData read_dxf(const std::string& label, std::string_view bytes, const DxfReadOptions& options,
                      Progress& progress);

}  // namespace adit::dxf
