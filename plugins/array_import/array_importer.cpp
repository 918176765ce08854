// The microseismic array importer plugin (SDK 2.2 DatasetImporter): sensors,
// ray paths and grid points (velocity, confidence) from delimited text.
#include "array_readers.h"

#include <adit/parameter_reading.h>
#include <adit/plugin.h>
#include <adit/viz/file_bytes.h>

namespace adit::array {
namespace {

class ArrayImporter final : public DatasetImporter {
 public:
  std::string id() const override { return "adit.importer.array_csv"; }
  std::string name() const override { return "Sensors, ray paths and grid points (CSV)"; }
  std::string description() const override {
    return "Reads a microseismic array's files from comma, semicolon, tab or whitespace delimited text with a "
           "header line: sensors (a name and x/y/z, easting/northing/elevation or depth a row), ray paths "
           "(source_x.. and receiver_x.. a row, e.g. with travel_time) or grid points (x, y, z and values such "
           "as velocity and confidence, on a regular lattice in any order). Every other numeric column is kept. "
           "Rows without coordinates are skipped and counted, NaN cells counted per column.";
  }
  std::vector<ParamDesc> parameters() const override {
    return {choice_param("content", "auto", {"auto", "sensors", "rays", "grid"},
                         "What the file holds; auto: rays when it has source and receiver coordinates, "
                         "sensors when it has a name column, else grid points."),
            text_param("name_column", "", "Sensors: header of the name column; empty: found by name."),
            real_param("lattice_tolerance", 1e-3, "",
                       "Grid points: how far a point may lie from its lattice node, as a fraction of the "
                       "spacing.",
                       0.0, 0.49)};
  }
  std::vector<std::string> extensions() const override { return {".csv", ".tsv"}; }

  ImportedDataset read_dataset(const std::string& path, const ParamValues& params,
                               Progress& progress) const override {
    const ParameterReader param(*this, params);
    const std::string bytes = viz::read_file_bytes(path);
    progress.report(0.0, "reading " + path);
    std::string content = param.choice("content");
    if (content == "auto") content = detect_content(path, bytes);
    ImportedDataset dataset;
    if (content == "sensors")
      dataset.labelled_points.push_back(read_sensors(path, bytes, {param.text("name_column")}, dataset.warnings));
    else if (content == "rays")
      dataset.segment_sets.push_back(read_rays(path, bytes, dataset.warnings));
    else
      dataset.grids.push_back(read_grid_points(path, bytes, dataset.warnings, param.real("lattice_tolerance")));
    progress.report(1.0, "read " + path);
    return dataset;
  }

  // What of it ImportedData holds: sensors and grid points as point sets,
  // rays as two-point polylines.
  ImportedData read(const std::string& path, const ParamValues& params, Progress& progress) const override {
    ImportedDataset dataset = read_dataset(path, params, progress);
    ImportedData data;
    data.warnings = std::move(dataset.warnings);
    for (LabelledPoints& sensors : dataset.labelled_points)
      data.point_sets.push_back({sensors.name, std::move(sensors.positions), std::move(sensors.attributes)});
    for (const SegmentSet& rays : dataset.segment_sets)
      for (std::size_t s = 0; s < rays.starts.size(); ++s)
        data.polylines.push_back({"ray " + std::to_string(s + 1), rays.name, {rays.starts[s], rays.ends[s]}, false});
    for (Grid3D& grid : dataset.grids) {
      PointSet points{grid.name, {}, std::move(grid.fields)};
      for (int k = 0; k < grid.dims[2]; ++k)
        for (int j = 0; j < grid.dims[1]; ++j)
          for (int i = 0; i < grid.dims[0]; ++i) points.positions.push_back(grid.point(i, j, k));
      data.point_sets.push_back(std::move(points));
    }
    return data;
  }
};

}  // namespace
}  // namespace adit::array

ADIT_PLUGIN("adit.array_import", "Sensors, ray paths and grid points", "1.0.0", "importer") {
  registrar.add<adit::array::ArrayImporter>();
}

