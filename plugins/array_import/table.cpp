#include "table.h"


#include <adit/error.h>
#include <adit/viz/delimited_text.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace adit::array {
namespace {

std::string lower(const std::string& text) {
  std::string out;
  for (unsigned char c : text) out += static_cast<char>(std::tolower(c));
  return out;
}

bool is_missing(const std::string& cell) {
  const std::string l = lower(cell);
  return l.empty() || l == "nan" || l == "na" || l == "n/a" || l == "null";
}

bool is_skipped(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

std::string Table::where(std::size_t row) const { return path + ":" + std::to_string(lines[row]) + ": "; }

Table read_table(const std::string& path, const std::string& bytes) {
  Table table;
  table.path = path;
  std::optional<viz::Delimiter> delimiter;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\0') != std::string::npos)
      throw Error(path + ":" + std::to_string(line_number) + ": not text (a NUL byte)");
    if (is_skipped(line)) continue;
    if (!delimiter) {
      delimiter = viz::detect_delimiter(line);
      table.header = viz::split_cells(line, *delimiter);
      table.header_line = line_number;
      continue;
    }
    std::vector<std::string> cells = viz::split_cells(line, *delimiter);
    if (cells.size() != table.header.size())
      throw Error(path + ":" + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                  " cells, the header has " + std::to_string(table.header.size()));
    table.cells.push_back(std::move(cells));
    table.lines.push_back(line_number);
  }
  if (table.header.empty()) throw Error(path + ": empty file (no header line)");
  if (table.cells.empty()) throw Error(path + ": no data rows after the header");
  return table;
}

std::optional<std::size_t> find_column(const Table& table, const std::vector<std::string>& names,
                                       const std::string& requested) {
  if (!requested.empty()) {
    for (std::size_t c = 0; c < table.header.size(); ++c)
      if (lower(table.header[c]) == lower(requested)) return c;
    throw Error(table.path + ":" + std::to_string(table.header_line) +
                ": no column '" + requested + "' in the header");
  }
  for (const std::string& name : names)
    for (std::size_t c = 0; c < table.header.size(); ++c)
      if (viz::normalised(table.header[c]) == name) return c;
  return std::nullopt;
}

double number(const Table& table, std::size_t row, std::size_t column) {
  const std::string& cell = table.cells[row][column];
  if (is_missing(cell)) return std::numeric_limits<double>::quiet_NaN();
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (*first == '+') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || std::isinf(value))
    throw Error(table.where(row) + "column '" + table.header[column] + "': '" + cell + "' is not a number");
  return value;
}

double NanCounter::read(std::size_t row, std::size_t column) {
  const double value = number(table_, row, column);
  if (std::isnan(value)) ++counts_[column];
  return value;
}

std::string NanCounter::describe() const {
  std::string text;
  for (std::size_t c = 0; c < counts_.size(); ++c)
    if (counts_[c] > 0)
      text += (text.empty() ? "" : ", ") + table_.header[c] + " " + std::to_string(counts_[c]);
  return text.empty() ? text : "NaN cells: " + text;
}

}  // namespace adit::array
