#include "surface_reader.h"

#include "readers.h"
#include "text_source.h"

#include <adit/viz/file_bytes.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace adit::surface_io {

const std::vector<std::string>& surface_extensions() {
  static const std::vector<std::string> extensions{".obj", ".stl", ".off"};
  return extensions;
}

ImportedData read_surface_file(const std::string& path, const viz::AxisMapping& mapping,
                               Progress& progress) {
  std::filesystem::path file(path);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string bytes = viz::read_file_bytes(path);
  ImportedData data;
  if (ext == ".obj") data = read_obj(path, bytes, progress);
  else if (ext == ".stl") data = read_stl(path, bytes, progress);
  else if (ext == ".off") data = read_off(path, bytes, progress);
  else throw Error(path + ": not a surface file (expected .obj, .stl or .off)");
  for (TriangleSurface& s : data.surfaces) {
    if (s.name.empty()) s.name = file.stem().string();
    viz::map_surface(s, mapping);
  }
  return data;
}

}  // namespace adit::surface_io
