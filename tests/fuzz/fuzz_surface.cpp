// Fuzz target for the surface readers. The first byte picks the format
// (by value mod 3: OBJ, STL, OFF); the rest is the file. Bad input must end
// in adit::Error; whatever is returned must be valid (indices in range,
// finite coordinates), or the target aborts so the fuzzer reports it.
#include "readers.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {
void require(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  adit::SilentProgress progress;
  try {
    adit::ImportedData result;
    switch (data[0] % 3) {
      case 0: result = adit::surface_io::read_obj("fuzz.obj", bytes, progress); break;
      case 1: result = adit::surface_io::read_stl("fuzz.stl", bytes, progress); break;
      default: result = adit::surface_io::read_off("fuzz.off", bytes, progress); break;
    }
    for (const adit::TriangleSurface& s : result.surfaces) {
      for (const adit::Vec3& v : s.vertices) require(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
      for (const adit::Triangle& t : s.triangles)
        for (std::uint32_t i : t) require(i < s.vertices.size());
    }
  } catch (const adit::Error&) {
  }
  return 0;
}
