#include "array_readers.h"
#include "position_columns.h"
#include "table.h"

#include <adit/error.h>

#include <cmath>
#include <filesystem>

namespace adit::array {
namespace {

const std::vector<std::string> kSource = {"source", "src", "s", "event", "from"};
const std::vector<std::string> kReceiver = {"receiver", "rec", "r", "sensor", "station", "to"};

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

SegmentSet read_rays(const std::string& path, const std::string& bytes, std::vector<std::string>& warnings) {
  const Table table = read_table(path, bytes);
  const PositionColumns source = find_position(table, kSource, "ray source");
  const PositionColumns receiver = find_position(table, kReceiver, "ray receiver");
  NanCounter nan(table);
  SegmentSet rays;
  rays.name = std::filesystem::path(path).stem().string();
  std::vector<std::size_t> attribute_columns;
  for (std::size_t c = 0; c < table.header.size(); ++c)
    if (!source.uses(c) && !receiver.uses(c)) attribute_columns.push_back(c);
  // A text column (an event id, a sensor name) is no attribute.
  std::vector<Field> attributes;
  std::vector<std::size_t> numeric;
  for (std::size_t c : attribute_columns) {
    // Text when its first filled cell is no number; after that, a cell that
    // is no number is an error (number() throws naming the line).
    bool is_number = true;
    for (std::size_t row = 0; row < table.cells.size(); ++row) {
      try {
        if (!std::isnan(number(table, row, c))) break;
      } catch (const Error&) {
        is_number = false;
        break;
      }
    }
    if (!is_number) continue;
    numeric.push_back(c);
    attributes.emplace_back().name = table.header[c];
  }
  std::size_t skipped = 0;
  for (std::size_t row = 0; row < table.cells.size(); ++row) {
    const Vec3 from = source.read(row, nan);
    const Vec3 to = receiver.read(row, nan);
    if (!finite(from) || !finite(to)) {
      ++skipped;
      continue;
    }
    rays.starts.push_back(from);
    rays.ends.push_back(to);
    for (std::size_t a = 0; a < numeric.size(); ++a) attributes[a].values.push_back(nan.read(row, numeric[a]));
  }
  if (rays.starts.empty()) throw Error(path + ": no ray with both ends' coordinates");
  for (Field& f : attributes) rays.attributes.fields.push_back(std::move(f));
  if (skipped) warnings.push_back(path + ": " + std::to_string(skipped) + " rows without both ends skipped");
  if (const std::string n = nan.describe(); !n.empty()) warnings.push_back(path + ": " + n);
  return rays;
}

}  // namespace adit::array
