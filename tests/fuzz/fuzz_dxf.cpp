// Fuzz target for the DXF reader (dxflib underneath: treat it as untrusted-
// input code, see the toolchain notes on CVE-2021-21897). Bad input must
// end in adit::Error; polylines and surfaces returned must be valid.
#include "dxf_reader.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {
void require(bool ok) {
  if (!ok) std::abort();
}
bool finite(adit::Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  adit::SilentProgress progress;
  adit::dxf::DxfReadOptions options;
  options.max_points = 200000;  // keeps each run quick; the budget logic is what is exercised
  try {
    adit::ImportedData result = adit::dxf::read_dxf("fuzz.dxf", bytes, options, progress);
    for (const adit::Polyline& p : result.polylines) {
      require(p.points.size() >= 2);
      for (const adit::Vec3& v : p.points) require(finite(v));
    }
    for (const adit::TriangleSurface& s : result.surfaces) {
      for (const adit::Vec3& v : s.vertices) require(finite(v));
      for (const adit::Triangle& t : s.triangles)
        for (std::uint32_t i : t) require(i < s.vertices.size());
    }
  } catch (const adit::Error&) {
  }
  return 0;
}
