// A delimited text file as a table of numeric columns: the header line, and
// every data row's cells as numbers with its line number, as the sensor,
// ray and grid-point readers share it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace adit::array {

struct Table {
  std::string path;
  std::vector<std::string> header;
  std::size_t header_line = 0;
  std::vector<std::vector<std::string>> cells;  // per row, header.size() each
  std::vector<std::size_t> lines;               // per row, 1-based line number
  std::string where(std::size_t row) const;     // "file:line: "
};

// Splits `bytes` (the file at `path`): blank lines and lines starting with
// '#' are skipped, the first other line is the header. Throws adit::Error
// naming the file for an empty file or one with no data rows, and the file
// and line for a row with another number of cells than the header.
Table read_table(const std::string& path, const std::string& bytes);

// The column whose normalised header (viz::normalised) is one of
// `names`, tried in order; or the column named exactly `requested` (any
// case) when that is not empty, which must exist.
std::optional<std::size_t> find_column(const Table& table, const std::vector<std::string>& names,
                                       const std::string& requested = "");

// The cell as a number: NaN for an empty or "nan"/"na"/"null" cell. Throws
// adit::Error naming the file, line and column for text that is no number.
double number(const Table& table, std::size_t row, std::size_t column);

// Counts NaN cells per column and says so: "NaN cells: velocity 3, z 1".
class NanCounter {
 public:
  explicit NanCounter(const Table& table) : table_(table), counts_(table.header.size(), 0) {}
  double read(std::size_t row, std::size_t column);  // number(), counted
  // Empty when there were none.
  std::string describe() const;

 private:
  const Table& table_;
  std::vector<std::size_t> counts_;
};

}  // namespace adit::array
