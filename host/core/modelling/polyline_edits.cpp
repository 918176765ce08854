#include "core/modelling/polyline_edits.h"

#include <adit/error.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

namespace adit::core {
namespace {

std::string label(const Polyline& p, std::size_t index) {
  return "polyline " + std::to_string(index + 1) + (p.name.empty() ? "" : " '" + p.name + "'");
}

Polyline& polyline_at(PolylineSetData& set, std::size_t polyline) {
  if (polyline >= set.polylines.size())
    throw Error("no polyline " + std::to_string(polyline + 1) + " (the set has " +
                std::to_string(set.polylines.size()) + ")");
  return set.polylines[polyline];
}

void check_vertex(const Polyline& p, std::size_t polyline, std::size_t vertex) {
  if (vertex >= p.points.size())
    throw Error(label(p, polyline) + ": no vertex " + std::to_string(vertex + 1) + " (it has " +
                std::to_string(p.points.size()) + ")");
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_finite(const Polyline& p, std::size_t polyline, Vec3 v) {
  if (!finite(v)) throw Error(label(p, polyline) + ": coordinates must be finite numbers");
}

// One number of a typed line; strtod alone would accept "1.5abc" as 1.5.
double parse_number(const std::string& token, std::size_t line) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0')
    throw Error("line " + std::to_string(line) + ": '" + token + "' is not a number");
  if (!std::isfinite(value) || errno == ERANGE)
    throw Error("line " + std::to_string(line) + ": '" + token + "' is not a finite number");
  return value;
}

}  // namespace

std::size_t minimum_points(bool closed) { return closed ? 3 : 2; }

Polyline parse_polyline(const std::string& text, bool closed, const std::string& name) {
  Polyline polyline;
  polyline.name = name;
  polyline.closed = closed;
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string word; words >> word;) tokens.push_back(word);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    if (tokens.size() != 3)
      throw Error("line " + std::to_string(number) + ": expected three numbers x y z, got " +
                  std::to_string(tokens.size()) + " values");
    polyline.points.push_back(
        {parse_number(tokens[0], number), parse_number(tokens[1], number), parse_number(tokens[2], number)});
  }
  if (polyline.points.size() < minimum_points(closed))
    throw Error(std::string(closed ? "a closed" : "an open") + " polyline needs at least " +
                std::to_string(minimum_points(closed)) + " points, got " +
                std::to_string(polyline.points.size()));
  return polyline;
}

std::string polyline_text(const Polyline& polyline) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (Vec3 p : polyline.points) out << p.x << " " << p.y << " " << p.z << "\n";
  return out.str();
}

PolylineSetData with_polyline_added(PolylineSetData set, Polyline polyline) {
  const std::size_t index = set.polylines.size();
  if (polyline.points.size() < minimum_points(polyline.closed))
    throw Error(label(polyline, index) + ": needs at least " + std::to_string(minimum_points(polyline.closed)) +
                " points");
  for (Vec3 p : polyline.points) check_finite(polyline, index, p);
  set.polylines.push_back(std::move(polyline));
  return set;
}

PolylineSetData with_polyline_deleted(PolylineSetData set, std::size_t polyline) {
  polyline_at(set, polyline);
  set.polylines.erase(set.polylines.begin() + static_cast<std::ptrdiff_t>(polyline));
  return set;
}

PolylineSetData with_vertex_moved(PolylineSetData set, std::size_t polyline, std::size_t vertex, Vec3 to) {
  Polyline& p = polyline_at(set, polyline);
  check_vertex(p, polyline, vertex);
  check_finite(p, polyline, to);
  p.points[vertex] = to;
  return set;
}

PolylineSetData with_vertex_inserted(PolylineSetData set, std::size_t polyline, std::size_t after,
                                     std::optional<Vec3> at) {
  Polyline& p = polyline_at(set, polyline);
  check_vertex(p, polyline, after);
  Vec3 point;
  if (at) {
    check_finite(p, polyline, *at);
    point = *at;
  } else if (after + 1 < p.points.size() || p.closed) {
    const Vec3 next = p.points[(after + 1) % p.points.size()];
    point = 0.5 * (p.points[after] + next);
  } else {
    // After the end of an open polyline: continue its last segment.
    point = p.points[after] + (p.points[after] - p.points[after - 1]);
  }
  p.points.insert(p.points.begin() + static_cast<std::ptrdiff_t>(after + 1), point);
  return set;
}

PolylineSetData with_vertex_deleted(PolylineSetData set, std::size_t polyline, std::size_t vertex) {
  Polyline& p = polyline_at(set, polyline);
  check_vertex(p, polyline, vertex);
  if (p.points.size() <= minimum_points(p.closed))
    throw Error(label(p, polyline) + ": cannot delete vertex " + std::to_string(vertex + 1) + ": " +
                (p.closed ? "a closed" : "an open") + " polyline needs at least " +
                std::to_string(minimum_points(p.closed)) + " points");
  p.points.erase(p.points.begin() + static_cast<std::ptrdiff_t>(vertex));
  return set;
}

PolylineSetData with_closed(PolylineSetData set, std::size_t polyline, bool closed) {
  Polyline& p = polyline_at(set, polyline);
  if (closed && p.points.size() < 3)
    throw Error(label(p, polyline) + ": cannot close a polyline of " + std::to_string(p.points.size()) +
                " points (needs at least 3)");
  p.closed = closed;
  return set;
}

}  // namespace adit::core
