// What each coordinate axis of a file or model means in the world: x, y and z
// are each one of east / north / up / west / south / down. Importers map file
// coordinates into the model's frame with these, exporters map back. The
// frames are vocabulary of the whole program (model files, the host, the
// importers), so they live in namespace adit beside Vec3, not adit::viz.
#pragma once

#include <adit/geometry.h>

#include <array>
#include <optional>
#include <string>

namespace adit {

enum class WorldDirection { East, North, Up, West, South, Down };

// "east", "north", ... (lower case, as in model files).
const char* direction_name(WorldDirection direction);
std::optional<WorldDirection> parse_direction(const std::string& name);  // case-insensitive

struct Axes {
  std::array<WorldDirection, 3> xyz{WorldDirection::East, WorldDirection::North,
                                    WorldDirection::Up};
};
bool operator==(const Axes& a, const Axes& b);
inline bool operator!=(const Axes& a, const Axes& b) { return !(a == b); }

// Each world line (east-west, north-south, up-down) used by exactly one axis.
bool is_valid(const Axes& axes);
// True when the frame is right-handed (x cross y = z). Mapping between frames
// of different handedness mirrors geometry: triangle windings must be flipped.
bool is_right_handed(const Axes& axes);

// Coordinates in the frame `axes` <-> east, north, up. Axes must be valid.
Vec3 to_enu(const Axes& axes, Vec3 p);
Vec3 from_enu(const Axes& axes, Vec3 enu);

// File coordinates (frame file_axes) -> model coordinates (frame model_axes),
// and back. Both frames must be valid.
Vec3 file_to_model(const Axes& file_axes, const Axes& model_axes, Vec3 p);
Vec3 model_to_file(const Axes& file_axes, const Axes& model_axes, Vec3 p);
// True when file_to_model mirrors (flip triangle winding on import/export).
bool mapping_mirrors(const Axes& file_axes, const Axes& model_axes);

// Which model axis (0, 1, 2) points up or down, and +1 when it points up,
// -1 when down; nullopt when no axis is vertical (cannot happen for valid axes).
struct VerticalAxis {
  int index = 2;
  int sign = 1;
};
VerticalAxis vertical_axis(const Axes& axes);

// A file's axis convention relative to the model frame, as the importers'
// `axes` parameter writes it: for each model axis, the file axis it comes
// from and a sign ("y x -z": model x = file y, model y = file x, model
// z = -file z; a file with x = north, y = east, z = down read into an
// east-north-up model). Importers apply to_model, exporters to_file, so the
// same text round-trips.
struct FileAxisMapping {
  std::array<int, 3> source{0, 1, 2};  // file axis (0 x, 1 y, 2 z) of each model axis
  std::array<int, 3> sign{1, 1, 1};    // +1 or -1
};
bool operator==(const FileAxisMapping& a, const FileAxisMapping& b);

// "x y z", "y,x,-z", "+y -x z"; or the world direction of each file axis,
// "north,east,down", taken relative to model_axes. Throws adit::Error
// quoting the text.
FileAxisMapping parse_file_axis_mapping(const std::string& text, const Axes& model_axes = Axes{});
// The mapping between a file in frame file_axes and the model frame.
FileAxisMapping file_axis_mapping(const Axes& file_axes, const Axes& model_axes);
// "y x -z": the text parse_file_axis_mapping reads back to the same mapping.
std::string mapping_text(const FileAxisMapping& mapping);

Vec3 to_model(const FileAxisMapping& mapping, Vec3 file_point);
Vec3 to_file(const FileAxisMapping& mapping, Vec3 model_point);
// True for a reflection (determinant -1): triangle windings must be reversed
// so normals keep pointing the same physical way.
bool mirrors(const FileAxisMapping& mapping);
bool is_identity(const FileAxisMapping& mapping);

}  // namespace adit
