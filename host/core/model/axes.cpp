#include "core/model/axes.h"

#include <adit/error.h>

#include <algorithm>
#include <cctype>

namespace adit::core {
namespace {

// Unit vector of a world direction in east, north, up components.
Vec3 enu_vector(WorldDirection d) {
  switch (d) {
    case WorldDirection::East: return {1, 0, 0};
    case WorldDirection::North: return {0, 1, 0};
    case WorldDirection::Up: return {0, 0, 1};
    case WorldDirection::West: return {-1, 0, 0};
    case WorldDirection::South: return {0, -1, 0};
    case WorldDirection::Down: return {0, 0, -1};
  }
  return {};
}

// 0 east-west, 1 north-south, 2 up-down.
int world_line(WorldDirection d) { return static_cast<int>(d) % 3; }

void require_valid(const Axes& axes) {
  if (!is_valid(axes))
    throw Error("axes: x, y and z must each lie along a different one of east-west, "
                "north-south, up-down");
}

}  // namespace

const char* direction_name(WorldDirection direction) {
  switch (direction) {
    case WorldDirection::East: return "east";
    case WorldDirection::North: return "north";
    case WorldDirection::Up: return "up";
    case WorldDirection::West: return "west";
    case WorldDirection::South: return "south";
    case WorldDirection::Down: return "down";
  }
  return "?";
}

std::optional<WorldDirection> parse_direction(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (WorldDirection d : {WorldDirection::East, WorldDirection::North, WorldDirection::Up,
                           WorldDirection::West, WorldDirection::South, WorldDirection::Down})
    if (lower == direction_name(d)) return d;
  return std::nullopt;
}

bool operator==(const Axes& a, const Axes& b) { return a.xyz == b.xyz; }

bool is_valid(const Axes& axes) {
  bool used[3] = {false, false, false};
  for (WorldDirection d : axes.xyz) {
    if (used[world_line(d)]) return false;
    used[world_line(d)] = true;
  }
  return true;
}

bool is_right_handed(const Axes& axes) {
  Vec3 x = enu_vector(axes.xyz[0]), y = enu_vector(axes.xyz[1]), z = enu_vector(axes.xyz[2]);
  return dot(cross(x, y), z) > 0;
}

Vec3 to_enu(const Axes& axes, Vec3 p) {
  require_valid(axes);
  return p.x * enu_vector(axes.xyz[0]) + p.y * enu_vector(axes.xyz[1]) +
         p.z * enu_vector(axes.xyz[2]);
}

Vec3 from_enu(const Axes& axes, Vec3 enu) {
  require_valid(axes);
  // The axis vectors are orthonormal, so the inverse is the transpose.
  return {dot(enu, enu_vector(axes.xyz[0])), dot(enu, enu_vector(axes.xyz[1])),
          dot(enu, enu_vector(axes.xyz[2]))};
}

Vec3 file_to_model(const Axes& file_axes, const Axes& model_axes, Vec3 p) {
  return from_enu(model_axes, to_enu(file_axes, p));
}

Vec3 model_to_file(const Axes& file_axes, const Axes& model_axes, Vec3 p) {
  return from_enu(file_axes, to_enu(model_axes, p));
}

bool mapping_mirrors(const Axes& file_axes, const Axes& model_axes) {
  return is_right_handed(file_axes) != is_right_handed(model_axes);
}

VerticalAxis vertical_axis(const Axes& axes) {
  for (int i = 0; i < 3; ++i) {
    if (axes.xyz[i] == WorldDirection::Up) return {i, 1};
    if (axes.xyz[i] == WorldDirection::Down) return {i, -1};
  }
  throw Error("axes: no axis is up or down");
}

}  // namespace adit::core
