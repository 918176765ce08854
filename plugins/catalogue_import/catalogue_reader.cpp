#include "catalogue_reader.h"

#include "origin_time.h"

#include <adit/error.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

namespace adit::catalogue {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kLinesListed = 10;  // line numbers named per kind of skipped row

bool is_missing(const std::string& cell) {
  std::string lower;
  for (unsigned char c : cell) lower += static_cast<char>(std::tolower(c));
  return lower.empty() || lower == "nan" || lower == "na" || lower == "n/a" || lower == "null" ||
         lower == "-";
}

// A number, NaN for a missing cell, or nothing when the text is not a number.
std::optional<double> parse_number(const std::string& cell) {
  if (is_missing(cell)) return kNaN;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (*first == '+') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || std::isinf(value)) return std::nullopt;
  return value;
}

// How a coordinate column's unit converts to metres.
double metres_per(const std::string& unit, const std::string& column,
                  std::vector<std::string>& warnings) {
  std::string u;
  for (unsigned char c : unit) u += static_cast<char>(std::tolower(c));
  if (u.empty() || u == "m" || u == "metres" || u == "meters") return 1.0;
  if (u == "km") return 1000.0;
  if (u == "ft") return 0.3048;
  warnings.push_back("column '" + column + "': unit '" + unit + "' not known, read as metres");
  return 1.0;
}

struct Attribute {
  std::size_t column;
  std::string name;
  std::string unit;
  enum class State { Unknown, Numeric, Text } state = State::Unknown;
  std::vector<double> values;
};

struct Skipped {
  std::size_t count = 0;
  std::string lines;
  void add(std::size_t line) {
    if (count++ < kLinesListed) lines += (lines.empty() ? "" : ", ") + std::to_string(line);
  }
  std::string describe(const std::string& why) const {
    return std::to_string(count) + " " + why + ": line" + (count == 1 ? " " : "s ") + lines +
           (count > kLinesListed ? ", ..." : "");
  }
};

std::string mapping_text(const std::vector<std::string>& header, const ColumnMap& map) {
  const auto q = [&](Role r) { return "'" + header[*map[r]] + "'"; };
  std::string text = "x <- " + q(Role::X) + ", y <- " + q(Role::Y) + ", z <- " +
                     (map.z_is_depth ? "-" + q(Role::Z) + " (depth positive down)" : q(Role::Z));
  if (map[Role::Time]) {
    text += ", time <- " + q(Role::Time);
  } else if (map.split_time()) {
    text += ", time <- ";
    bool first = true;
    for (Role r : {Role::Year, Role::Month, Role::Day, Role::Hour, Role::Minute, Role::Second})
      if (map[r]) {
        text += (first ? "" : " ") + q(r);
        first = false;
      }
  }
  if (map[Role::Time] || map.split_time()) text += std::string(" (") + kTimeUnit + ")";
  if (map[Role::Magnitude]) text += ", magnitude <- " + q(Role::Magnitude);
  if (map[Role::Energy]) text += ", energy <- " + q(Role::Energy) + " (J)";
  return text;
}

class Reader {
 public:
  Reader(const std::string& path, const std::string& bytes, const CatalogueOptions& options,
         Progress& progress)
      : path_(path), bytes_(bytes), options_(options), progress_(progress) {}

  ImportedData read() {
    if (bytes_.empty())
      throw Error(path_ + ": empty file (a header line naming the columns is expected)");
    if (const std::size_t nul = bytes_.find('\0'); nul != std::string::npos)
      throw Error(path_ + ": not a text file (a zero byte at offset " + std::to_string(nul) + ")");
    read_header();
    std::string line;
    while (next_line(line)) read_row(line);
    return finish();
  }

 private:
  bool next_line(std::string& line) {
    while (offset_ < bytes_.size()) {
      const std::size_t end = std::min(bytes_.find('\n', offset_), bytes_.size());
      line.assign(bytes_, offset_, end - offset_);
      offset_ = end + 1;
      ++line_number_;
      if ((line_number_ & 4095) == 0) {
        progress_.check();
        progress_.report(static_cast<double>(offset_) / static_cast<double>(bytes_.size()),
                         "reading events");
      }
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      return true;
    }
    return false;
  }

  std::string where() const { return path_ + ":" + std::to_string(line_number_) + ": "; }

  void read_header() {
    std::string line;
    if (!next_line(line)) throw Error(path_ + ": no header line (only blank or '#' lines)");
    delimiter_ = options_.delimiter.value_or(detect_delimiter(line));
    header_ = split_cells(line, delimiter_);
    if (delimiter_ == Delimiter::Whitespace) merge_units(header_);
    if (header_.size() < 3)
      throw Error(where() + "the header has " + std::to_string(header_.size()) +
                  " column(s) with the " + delimiter_name(delimiter_) +
                  " delimiter; x, y and z at least are needed");
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (header_[i].empty()) header_[i] = "column " + std::to_string(i + 1);
    ColumnRequest request = options_.columns;
    apply_preset(options_.preset, request);
    map_ = map_columns(header_, request, where());
    std::vector<bool> mapped(header_.size(), false);
    for (const auto& c : map_.column)
      if (c) mapped[*c] = true;
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (!mapped[i])
        attributes_.push_back(
            {i, normalised_name(header_[i]), unit_of(header_[i]), Attribute::State::Unknown, {}});
    for (Role r : {Role::X, Role::Y, Role::Z})
      scale_[static_cast<std::size_t>(r) - 7] =
          metres_per(unit_of(header_[*map_[r]]), header_[*map_[r]], warnings_);
    nan_counts_.assign(header_.size(), 0);
  }

  // Whitespace splits "Easting (m)" in two: the unit joins its name again.
  static void merge_units(std::vector<std::string>& header) {
    std::vector<std::string> merged;
    for (const std::string& cell : header) {
      if (!merged.empty() && !cell.empty() && (cell[0] == '(' || cell[0] == '['))
        merged.back() += " " + cell;
      else
        merged.push_back(cell);
    }
    header = std::move(merged);
  }

  // An attribute's name: the header without its unit, "MWBB (Mw)" -> "MWBB".
  static std::string normalised_name(const std::string& cell) {
    std::string name = cell.substr(0, cell.find_first_of("(["));
    while (!name.empty() && name.back() == ' ') name.pop_back();
    return name.empty() ? cell : name;
  }

  // The number in a mapped column; NaN when missing; an error when not a number.
  double number(const std::vector<std::string>& cells, std::size_t column) {
    const std::optional<double> v = parse_number(cells[column]);
    if (!v)
      throw Error(where() + "column '" + header_[column] + "': '" + cells[column] +
                  "' is not a number");
    if (std::isnan(*v)) ++nan_counts_[column];
    return *v;
  }

  void read_row(const std::string& line) {
    const std::vector<std::string> cells = split_cells(line, delimiter_);
    if (cells.size() != header_.size())
      throw Error(where() + std::to_string(cells.size()) + " cells, the header has " +
                  std::to_string(header_.size()) + " (" + delimiter_name(delimiter_) +
                  " delimited)");
    double xyz[3];
    for (Role r : {Role::X, Role::Y, Role::Z}) {
      const std::size_t a = static_cast<std::size_t>(r) - 7;
      xyz[a] = number(cells, *map_[r]) * scale_[a];
    }
    double time = kNaN;
    if (map_[Role::Time]) {
      time = time_cell(cells[*map_[Role::Time]]);
    } else if (map_.split_time()) {
      double parts[6];
      int k = 0;
      for (Role r : {Role::Year, Role::Month, Role::Day, Role::Hour, Role::Minute, Role::Second})
        parts[k++] = map_[r] ? number(cells, *map_[r]) : 0.0;
      if (std::none_of(parts, parts + 6, [](double v) { return std::isnan(v); })) {
        std::string problem;
        const std::optional<double> t =
            epoch_seconds(parts[0], parts[1], parts[2], parts[3], parts[4], parts[5], problem);
        if (!t) throw Error(where() + "origin time: " + problem);
        time = *t;
      }
    }
    const double magnitude = map_[Role::Magnitude] ? number(cells, *map_[Role::Magnitude]) : kNaN;
    const double energy = map_[Role::Energy] ? number(cells, *map_[Role::Energy]) : kNaN;
    if (energy < 0)
      throw Error(where() + "column '" + header_[*map_[Role::Energy]] + "': energy is negative");
    for (Attribute& a : attributes_) attribute_cell(a, cells[a.column]);
    if (std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2])) {
      no_coordinates_.add(line_number_);
      drop_last_attributes();
      return;
    }
    if ((map_[Role::Time] || map_.split_time()) && std::isnan(time)) {
      no_time_.add(line_number_);
      drop_last_attributes();
      return;
    }
    positions_.push_back({xyz[0], xyz[1], map_.z_is_depth ? -xyz[2] : xyz[2]});
    times_.push_back(time);
    magnitudes_.push_back(magnitude);
    energies_.push_back(energy);
  }

  double time_cell(const std::string& cell) {
    const std::size_t column = *map_[Role::Time];
    if (is_missing(cell)) {
      ++nan_counts_[column];
      return kNaN;
    }
    std::string problem;
    if (const std::optional<double> t = parse_iso_time(cell, problem)) return *t;
    if (const std::optional<double> seconds = parse_number(cell))
      return *seconds;  // already epoch seconds
    throw Error(where() + "column '" + header_[column] + "': " + problem);
  }

  void attribute_cell(Attribute& a, const std::string& cell) {
    const std::optional<double> v = parse_number(cell);
    if (a.state == Attribute::State::Text) return;
    if (!v) {
      if (a.state == Attribute::State::Numeric)
        throw Error(where() + "column '" + header_[a.column] + "': '" + cell + "' is not a number");
      a.state = Attribute::State::Text;  // its first value is text: a label column, not kept
      a.values.clear();
      return;
    }
    if (std::isnan(*v))
      ++nan_counts_[a.column];
    else
      a.state = Attribute::State::Numeric;
    a.values.push_back(*v);
  }

  void drop_last_attributes() {
    for (Attribute& a : attributes_)
      if (a.state != Attribute::State::Text && !a.values.empty()) a.values.pop_back();
  }

  ImportedData finish() {
    const std::string skipped = skipped_text();
    if (positions_.empty())
      throw Error(path_ + ": no usable rows" +
                  (skipped.empty() ? " after the header" : "; skipped rows: " + skipped));
    PointSet set;
    set.name = "events";
    set.positions = std::move(positions_);
    if (map_[Role::Time] || map_.split_time())
      set.attributes.set({"time", FieldKind::Scalar, kTimeUnit, times_});
    if (map_[Role::Magnitude])
      set.attributes.set({"magnitude", FieldKind::Scalar, "", magnitudes_});
    if (map_[Role::Energy]) {
      set.attributes.set({"energy", FieldKind::Scalar, "J", energies_});
    } else if (options_.energy_from_magnitude && map_[Role::Magnitude]) {
      std::vector<double> energy(magnitudes_.size());
      for (std::size_t i = 0; i < energy.size(); ++i)
        energy[i] = std::pow(10.0, 1.5 * magnitudes_[i] + 4.8);
      set.attributes.set({"energy", FieldKind::Scalar, "J", std::move(energy)});
      warnings_.push_back("energy from magnitude: log10 E[J] = 1.5 M + 4.8 (Gutenberg-Richter)");
    } else if (options_.energy_from_magnitude) {
      warnings_.push_back("energy_from_magnitude: no magnitude column, so no energy");
    }
    std::string kept, dropped;
    for (Attribute& a : attributes_) {
      if (a.state == Attribute::State::Text) {
        dropped += (dropped.empty() ? "'" : ", '") + header_[a.column] + "'";
        continue;
      }
      kept += (kept.empty() ? "" : ", ") + a.name;
      if (!set.attributes.find(a.name))
        set.attributes.set({a.name, FieldKind::Scalar, a.unit, std::move(a.values)});
    }
    ImportedData data;
    std::vector<std::string> warnings;
    warnings.push_back("mapped columns: " + mapping_text(header_, map_) +
                       (kept.empty() ? "" : "; attributes: " + kept) + " (" +
                       delimiter_name(delimiter_) + " delimited)");
    if (!map_[Role::Time] && !map_.split_time())
      warnings.push_back("no origin time column: events have no time");
    if (!dropped.empty()) warnings.push_back("not numeric, not kept: " + dropped);
    std::string nan;
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (nan_counts_[i])
        nan +=
            (nan.empty() ? "" : ", ") + ("'" + header_[i] + "' " + std::to_string(nan_counts_[i]));
    if (!nan.empty()) warnings.push_back("NaN cells: " + nan);
    if (!skipped.empty()) warnings.push_back("skipped rows: " + skipped);
    warnings.insert(warnings.end(), warnings_.begin(), warnings_.end());
    data.warnings = std::move(warnings);
    data.point_sets.push_back(std::move(set));
    return data;
  }

  std::string skipped_text() const {
    const std::size_t total = no_coordinates_.count + no_time_.count;
    if (total == 0) return {};
    std::string text = std::to_string(total) + " (";
    if (no_coordinates_.count) text += no_coordinates_.describe("without usable coordinates");
    if (no_coordinates_.count && no_time_.count) text += "; ";
    if (no_time_.count) text += no_time_.describe("without a usable origin time");
    return text + ")";
  }

  const std::string& path_;
  const std::string& bytes_;
  const CatalogueOptions& options_;
  Progress& progress_;
  std::size_t offset_ = 0, line_number_ = 0;
  Delimiter delimiter_ = Delimiter::Comma;
  std::vector<std::string> header_;
  ColumnMap map_;
  double scale_[3] = {1, 1, 1};
  std::vector<Attribute> attributes_;
  std::vector<std::size_t> nan_counts_;
  std::vector<Vec3> positions_;
  std::vector<double> times_, magnitudes_, energies_;
  Skipped no_coordinates_, no_time_;
  std::vector<std::string> warnings_;
};

}  // namespace

ImportedData read_catalogue(const std::string& path, const std::string& bytes,
                            const CatalogueOptions& options, Progress& progress) {
  return Reader(path, bytes, options, progress).read();
}

}  // namespace adit::catalogue
