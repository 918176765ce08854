#include "core/io/grid_file.h"

#include <adit/error.h>

#include <nlohmann/json.hpp>

#include <cstring>

namespace adit::core {
namespace {

using json = nlohmann::json;
constexpr const char* kFormat = "adit grid";

json blob(const void* data, std::size_t bytes) {
  std::vector<std::uint8_t> out(bytes);
  if (bytes) std::memcpy(out.data(), data, bytes);
  return json::binary(std::move(out));
}

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw Error(path + ": not a usable grid file: " + what);
}

const json& member(const json& object, const char* key, const std::string& path) {
  if (!object.is_object() || !object.contains(key))
    refuse(path, std::string("'") + key + "' is missing");
  return object.at(key);
}

const json::binary_t& bytes_of(const json& object, const char* key, std::size_t expected,
                               const std::string& path) {
  const json& value = member(object, key, path);
  if (!value.is_binary()) refuse(path, std::string("'") + key + "' is not a binary array");
  if (value.get_binary().size() != expected)
    refuse(path, std::string("'") + key + "' holds " + std::to_string(value.get_binary().size()) +
                     " bytes, expected " + std::to_string(expected));
  return value.get_binary();
}

}  // namespace

std::vector<std::uint8_t> grid_file_bytes(const Grid3D& grid) {
  json fields = json::array();
  for (const Field& f : grid.fields.fields)
    fields.push_back({{"name", f.name},
                      {"components", f.components()},
                      {"unit", f.unit},
                      {"values", blob(f.values.data(), f.values.size() * sizeof(double))}});
  const json file = {{"format", kFormat},
                     {"version", 1},
                     {"name", grid.name},
                     {"origin", {grid.origin.x, grid.origin.y, grid.origin.z}},
                     {"spacing", {grid.spacing.x, grid.spacing.y, grid.spacing.z}},
                     {"dims", grid.dims},
                     {"mask", blob(grid.mask.data(), grid.mask.size())},
                     {"fields", fields}};
  return json::to_cbor(file);
}

Grid3D parse_grid_file(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  json file;
  try {
    file = json::from_cbor(bytes);
  } catch (const json::exception& e) {
    refuse(path, std::string("damaged or truncated (") + e.what() + ")");
  }
  if (!file.is_object() || file.value("format", "") != kFormat)
    refuse(path, std::string("not an '") + kFormat + "' file");
  try {
    Grid3D grid;
    grid.name = member(file, "name", path).get<std::string>();
    const auto origin = member(file, "origin", path).get<std::array<double, 3>>();
    const auto spacing = member(file, "spacing", path).get<std::array<double, 3>>();
    grid.origin = {origin[0], origin[1], origin[2]};
    grid.spacing = {spacing[0], spacing[1], spacing[2]};
    grid.dims = member(file, "dims", path).get<std::array<int, 3>>();
    for (int d : grid.dims)
      if (d < 1) refuse(path, "a dimension is below 1");
    const std::size_t points = grid.point_count();
    const json::binary_t& mask = bytes_of(file, "mask", points, path);
    grid.mask.assign(mask.begin(), mask.end());
    for (const json& f : member(file, "fields", path)) {
      Field field;
      field.name = member(f, "name", path).get<std::string>();
      field.unit = member(f, "unit", path).get<std::string>();
      const int components = member(f, "components", path).get<int>();
      if (components != 1 && components != 3 && components != 6)
        refuse(path,
               "field '" + field.name + "' has " + std::to_string(components) + " components");
      field.kind = static_cast<FieldKind>(components);
      const json::binary_t& values =
          bytes_of(f, "values", points * components * sizeof(double), path);
      field.values.resize(points * components);
      if (!values.empty()) std::memcpy(field.values.data(), values.data(), values.size());
      grid.fields.set(std::move(field));
    }
    return grid;
  } catch (const json::exception& e) {
    refuse(path, e.what());
  }
}

}  // namespace adit::core
