// Helpers shared by the surface reader tests: independent checks of what a
// reader returned (edge counts, signed volume) and a temporary file.
#pragma once

#include <adit/geometry.h>

#include "signed_volume.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

namespace adit::surface_io::test {

using adit::test::signed_volume;

// True when every directed edge appears once and its reverse once.
inline bool closed_and_consistent(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) return false;
  }
  return true;
}

inline std::string asset(const std::string& name) {
  return std::string(ADIT_SOURCE_DIR) + "/assets/examples/surfaces/" + name;
}

// A file under the test binary directory, removed when the object dies.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& bytes)
      : path_(std::string(ADIT_BINARY_DIR) + "/tests/surface_io_tmp_" + name) {
    std::ofstream(path_, std::ios::binary) << bytes;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace adit::surface_io::test
