#include <adit/viz/value_list.h>

#include <adit/error.h>

#include <cmath>
#include <cstdlib>

namespace adit::viz {

std::vector<double> parse_value_list(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::string token;
  auto flush = [&]() {
    if (token.empty()) return;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
      throw Error(what + ": '" + token + "' is not a number");
    values.push_back(v);
    token.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ';' || c == ' ' || c == '\t') flush();
    else token += c;
  }
  flush();
  return values;
}

const Grid3D& select_grid(const VisualInput& input, const std::string& name) {
  if (input.grids.empty()) throw Error("the input has no grid results");
  if (name.empty()) return input.grids.front();
  std::string list;
  for (const Grid3D& g : input.grids) {
    if (g.name == name) return g;
    list += (list.empty() ? "'" : ", '") + g.name + "'";
  }
  throw Error("no grid named '" + name + "' (grids: " + list + ")");
}

}  // namespace adit::viz
