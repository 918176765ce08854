#include <adit/viz/delimited_text.h>

#include <algorithm>
#include <cctype>

namespace adit::viz {

const char* delimiter_name(Delimiter d) {
  switch (d) {
    case Delimiter::Comma:
      return "comma";
    case Delimiter::Semicolon:
      return "semicolon";
    case Delimiter::Tab:
      return "tab";
    case Delimiter::Whitespace:
      return "whitespace";
  }
  return "?";
}

Delimiter detect_delimiter(const std::string& header) {
  const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
  const long tabs = count('\t'), semicolons = count(';'), commas = count(',');
  if (tabs == 0 && semicolons == 0 && commas == 0) return Delimiter::Whitespace;
  if (tabs >= semicolons && tabs >= commas) return Delimiter::Tab;
  return semicolons >= commas ? Delimiter::Semicolon : Delimiter::Comma;
}

namespace {

bool blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && blank(s[a])) ++a;
  while (b > a && blank(s[b - 1])) --b;
  return s.substr(a, b - a);
}

}  // namespace

std::vector<std::string> split_cells(const std::string& line, Delimiter d) {
  const char separator = d == Delimiter::Comma ? ',' : d == Delimiter::Semicolon ? ';' : '\t';
  const auto is_separator = [&](char c) {
    return d == Delimiter::Whitespace ? blank(c) : c == separator;
  };
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, in_cell = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && trim(cell).empty()) {
      cell.clear();
      quoted = in_cell = true;
    } else if (is_separator(c)) {
      if (d == Delimiter::Whitespace && !in_cell) continue;
      cells.push_back(trim(cell));
      cell.clear();
      in_cell = false;
    } else {
      cell += c;
      in_cell = in_cell || !blank(c);
    }
  }
  if (d != Delimiter::Whitespace || in_cell) cells.push_back(trim(cell));
  return cells;
}

std::string normalised(const std::string& cell) {
  std::string out;
  int depth = 0;
  for (unsigned char c : cell) {
    if (c == '(' || c == '[')
      ++depth;
    else if ((c == ')' || c == ']') && depth > 0)
      --depth;
    else if (depth == 0 && !std::isspace(c) && c != '_' && c != '-' && c != '.')
      out += static_cast<char>(std::tolower(c));
  }
  return out;
}

std::string unit_of(const std::string& cell) {
  const std::size_t open = cell.find_first_of("([");
  if (open == std::string::npos) return {};
  const std::size_t close = cell.find_first_of(")]", open);
  if (close == std::string::npos) return {};
  std::string unit = cell.substr(open + 1, close - open - 1);
  while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  while (!unit.empty() && unit.back() == ' ') unit.pop_back();
  return unit;
}

}  // namespace adit::viz
