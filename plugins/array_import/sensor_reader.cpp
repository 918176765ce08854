#include "array_readers.h"
#include "position_columns.h"
#include "table.h"

#include <adit/error.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace adit::array {

namespace {
const std::vector<std::string> kNameColumns = {"name", "sensor", "sensorname", "sensorid", "station",
                                               "stationname", "id", "label", "channel"};
}  // namespace

LabelledPoints read_sensors(const std::string& path, const std::string& bytes, const SensorColumns& columns,
                            std::vector<std::string>& warnings) {
  const Table table = read_table(path, bytes);
  const std::optional<std::size_t> name = find_column(table, kNameColumns, columns.name);
  if (!name)
    throw Error(path + ":" + std::to_string(table.header_line) +
                ": no sensor name column in the header (name, sensor, station, id or label)");
  const PositionColumns position = find_position(table, {""}, "sensor");
  NanCounter nan(table);
  LabelledPoints sensors;
  sensors.name = std::filesystem::path(path).stem().string();
  std::vector<std::size_t> attribute_columns;
  for (std::size_t c = 0; c < table.header.size(); ++c)
    if (c != *name && !position.uses(c)) attribute_columns.push_back(c);
  std::vector<Field> attributes(attribute_columns.size());
  for (std::size_t a = 0; a < attribute_columns.size(); ++a) attributes[a].name = table.header[attribute_columns[a]];
  std::map<std::string, std::size_t> first_line;
  std::size_t skipped = 0;
  for (std::size_t row = 0; row < table.cells.size(); ++row) {
    const Vec3 p = position.read(row, nan);
    const std::string& label = table.cells[row][*name];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || label.empty()) {
      ++skipped;
      continue;
    }
    const auto [at, added] = first_line.emplace(label, table.lines[row]);
    if (!added)
      throw Error(table.where(row) + "sensor '" + label + "' again (first on line " + std::to_string(at->second) +
                  ")");
    sensors.positions.push_back(p);
    sensors.labels.push_back(label);
    for (std::size_t a = 0; a < attribute_columns.size(); ++a)
      attributes[a].values.push_back(nan.read(row, attribute_columns[a]));
  }
  if (sensors.positions.empty()) throw Error(path + ": no sensor with a name and three coordinates");
  for (Field& f : attributes) sensors.attributes.fields.push_back(std::move(f));
  if (skipped) warnings.push_back(path + ": " + std::to_string(skipped) + " rows without a name or coordinates skipped");
  if (const std::string n = nan.describe(); !n.empty()) warnings.push_back(path + ": " + n);
  return sensors;
}

}  // namespace adit::array
