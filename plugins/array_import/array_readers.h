// Readers of a microseismic array's files: sensors (a name and a position a
// row), ray paths (source and receiver positions a row) and grid points (a
// position and values a row, on a regular lattice: velocity, confidence).
// Every other numeric column is kept as an attribute (a grid's field).
// Rows whose coordinates are missing are skipped and counted, NaN cells
// counted per column; both go into the warnings. A file with no usable row
// is refused. Errors name the file and line.
#pragma once

#include <adit/dataset_importer.h>

#include <string>

namespace adit::array {

// Column names: "" finds them from the header (name / sensor / station /
// id / label for the name).
struct SensorColumns {
  std::string name;
};
LabelledPoints read_sensors(const std::string& path, const std::string& bytes, const SensorColumns& columns,
                            std::vector<std::string>& warnings);

// Source columns: source_x.. / src_x.. / sx.. / event_x.. (or easting,
// northing, elevation, depth after the prefix); receiver: receiver_x.. /
// rec_x.. / rx.. / sensor_x.. / station_x...
SegmentSet read_rays(const std::string& path, const std::string& bytes, std::vector<std::string>& warnings);

// The points must fill a regular lattice (each axis evenly spaced, every
// node once, any order); a point off the lattice, a node given twice or a
// missing node is refused naming its line (or the node). `tolerance` is a
// fraction of each axis's spacing.
Grid3D read_grid_points(const std::string& path, const std::string& bytes, std::vector<std::string>& warnings,
                        double tolerance = 1e-6);

// What a file holds, from its header: "sensors" (a name column), "rays"
// (source and receiver coordinates) or "grid" (anything else with x, y, z).
std::string detect_content(const std::string& path, const std::string& bytes);

}  // namespace adit::array
