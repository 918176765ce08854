// SDK 2.2: importers of what ImportedData (2.0) has no member for, whose
// layout cannot change within SDK 2.x: sampled grids (tomography velocity
// and its confidence), named points (the sensors of a microseismic array)
// and straight segments with attributes (ray paths, source to receiver).
// The host finds a DatasetImporter by dynamic_cast, as FieldVisualizer, and
// asks it for read_dataset; a host of SDK 2.0 or 2.1 sees a plain Importer.
#pragma once

#include <adit/grid.h>
#include <adit/importer.h>

#include <string>
#include <vector>

namespace adit {

// Named points, e.g. sensors.
//   positions, labels  #P each (labels are what picking shows: "G07")
//   attributes         per point, e.g. "gain"
struct LabelledPoints {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::string> labels;
  FieldSet attributes;
};

// Straight segments, e.g. ray paths from a source (event) to a receiver
// (sensor).
//   starts, ends  #S each
//   attributes    per segment, e.g. "travel_time" (s)
struct SegmentSet {
  std::string name;
  std::vector<Vec3> starts;
  std::vector<Vec3> ends;
  FieldSet attributes;
};

struct ImportedDataset {
  std::vector<Grid3D> grids;  // point fields by name, e.g. "velocity", "confidence"
  std::vector<LabelledPoints> labelled_points;
  std::vector<SegmentSet> segment_sets;
  std::string length_unit = "m";
  std::vector<std::string> warnings;  // skipped rows, NaN cells per column...
};

class ADIT_SDK_API DatasetImporter : public Importer {
 public:
  // Everything the file holds. Throws adit::Error naming the file and line
  // on bad input, as read does. Importer::read of the same file returns what
  // of it ImportedData holds (e.g. a grid's points as a PointSet), so a
  // host that does not know this interface still shows something true.
  virtual ImportedDataset read_dataset(const std::string& path, const ParamValues& params,
                                       Progress& progress) const = 0;
};

}  // namespace adit
