// The format readers. Each takes the file's bytes and a label naming the
// file in messages ("sphere.obj:12: ..."), so tests and fuzz targets can
// feed memory directly. They throw adit::Error on malformed input and never
// allocate more than a small multiple of the input size.
#pragma once

#include <adit/importer.h>
#include <adit/progress.h>

#include <string>
#include <string_view>

namespace adit::surface_io {

// Wavefront OBJ: v and f records (polygons fan-triangulated, negative
// indices relative), each g / o name starts a surface of that name.
ImportedData read_obj(const std::string& label, std::string_view bytes, Progress& progress);

// STL, ASCII or binary (told apart by the binary size rule), corners welded
// into shared nodes by exact coincidence; each ASCII solid is a surface.
ImportedData read_stl(const std::string& label, std::string_view bytes, Progress& progress);

// OFF (also COFF / NOFF / CNOFF headers): one surface, polygons fanned.
ImportedData read_off(const std::string& label, std::string_view bytes, Progress& progress);

}  // namespace adit::surface_io
