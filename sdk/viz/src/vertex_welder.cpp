#include <adit/viz/vertex_welder.h>

#include <adit/error.h>

#include <cstring>
#include <limits>

namespace adit::viz {

namespace {
std::uint64_t bits(double value) {
  value += 0.0;  // turns -0.0 into +0.0
  std::uint64_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}
}  // namespace

std::size_t VertexWelder::KeyHash::operator()(const Key& k) const {
  // splitmix-style mixing of the three bit patterns
  std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
  h ^= (k.y + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
  h ^= (k.z + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2));
  h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

std::uint32_t VertexWelder::add(Vec3 point) {
  Key key{bits(point.x), bits(point.y), bits(point.z)};
  auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(vertices_.size()));
  if (inserted) {
    if (vertices_.size() >= std::numeric_limits<std::uint32_t>::max())
      throw Error("too many vertices for one surface");
    vertices_.push_back(point);
  }
  return it->second;
}

}  // namespace adit::viz
