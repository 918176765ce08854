// Importers read files (DXF drawings, surface meshes, seismic catalogues)
// into plain SDK data.
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit {

struct ImportedData {
  std::vector<Polyline> polylines;
  std::vector<TriangleSurface> surfaces;
  std::vector<PointSet> point_sets;
  std::string length_unit = "m";      // what coordinates were converted to
  std::vector<std::string> warnings;  // skipped entities etc., for the log
};

class ADIT_SDK_API Importer : public Component {
 public:
  // Lower-case file extensions with the dot, e.g. {".obj", ".stl"}.
  virtual std::vector<std::string> extensions() const = 0;
  // Throws adit::Error naming the file and the line or entity on bad input.
  virtual ImportedData read(const std::string& path, const ParamValues& params,
                            Progress& progress) const = 0;
};

}  // namespace adit
