#include "core/analysis/line_query.h"

#include <adit/error.h>
#include <adit/viz/principal_stress.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace adit::core {

namespace {

const char* const kStressFields[] = {"sxx", "syy", "szz", "sxy", "syz", "szx", "s1", "s2", "s3"};
const char* const kDisplacementFields[] = {"ux", "uy", "uz"};

// The points' stresses as a field set (zero inside openings, never read).
FieldSet stress_fields(const std::vector<PointResult>& results) {
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * results.size(), 0.0)};
  for (std::size_t i = 0; i < results.size(); ++i)
    if (!results[i].inside)
      std::copy(results[i].stress.begin(), results[i].stress.end(), stress.values.begin() + 6 * i);
  FieldSet fields;
  fields.set(std::move(stress));
  return fields;
}

}  // namespace

std::vector<Vec3> line_points(const Vec3& a, const Vec3& b, int samples) {
  if (samples < 2) throw Error("a line needs at least 2 samples, got " + std::to_string(samples));
  if (distance(a, b) == 0) throw Error("the line's start and end points are the same");
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i)
    points.push_back(a + (double(i) / double(samples - 1)) * (b - a));
  return points;
}

PointQuery query_points(const Solution& solution, std::vector<Vec3> points,
                        const MaterialStrength* strength, const std::string& source,
                        Progress& progress) {
  PointQuery query;
  query.results = solution.evaluate(points, progress);
  query.points = std::move(points);
  if (strength) query.strength_factors = strength->factors(stress_fields(query.results), source);
  return query;
}

std::vector<std::string> query_fields(const PointQuery& query) {
  std::vector<std::string> fields(std::begin(kStressFields), std::end(kStressFields));
  fields.insert(fields.end(), std::begin(kDisplacementFields), std::end(kDisplacementFields));
  if (!query.strength_factors.empty()) fields.push_back("strength_factor");
  return fields;
}

std::string query_field_unit(const std::string& field) {
  if (field.size() == 2 && field[0] == 'u') return "m";
  if (field == "strength_factor") return "";
  return "MPa";
}

double query_value(const PointQuery& query, std::size_t i, const std::string& field) {
  const std::vector<std::string> fields = query_fields(query);
  const auto known = std::find(fields.begin(), fields.end(), field);
  if (known == fields.end()) {
    std::string names;
    for (const std::string& name : fields) names += (names.empty() ? "" : ", ") + name;
    throw Error("no field '" + field + "' at the points (known: " + names + ")");
  }
  const PointResult& r = query.results.at(i);
  if (r.inside) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::size_t(known - fields.begin());
  if (k < 6) return r.stress[k];
  if (k < 9) return viz::principal_stresses(r.stress).values[k - 6];
  if (k < 12) return k == 9 ? r.displacement.x : k == 10 ? r.displacement.y : r.displacement.z;
  return query.strength_factors.at(i);
}

double query_distance(const PointQuery& query, std::size_t i) {
  return distance(query.points.front(), query.points.at(i));
}

std::string query_csv(const PointQuery& query) {
  const std::vector<std::string> fields = query_fields(query);
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << (query.along_line ? "distance," : "") << "x,y,z";
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (fields[k] != "strength_factor") out << ',' << fields[k];
  out << ",inside" << (query.strength_factors.empty() ? "" : ",strength_factor") << "\n";
  for (std::size_t i = 0; i < query.points.size(); ++i) {
    const PointResult& r = query.results[i];
    const Vec3& p = query.points[i];
    if (query.along_line) out << query_distance(query, i) << ',';
    out << p.x << ',' << p.y << ',' << p.z;
    if (r.inside) {  // no values inside an opening
      out << std::string(fields.size() - (query.strength_factors.empty() ? 0 : 1), ',') << ",1"
          << (query.strength_factors.empty() ? "" : ",") << "\n";
      continue;
    }
    const viz::PrincipalStresses principal = viz::principal_stresses(r.stress);
    for (double s : r.stress) out << ',' << s;
    for (double s : principal.values) out << ',' << s;
    out << ',' << r.displacement.x << ',' << r.displacement.y << ',' << r.displacement.z << ",0";
    if (!query.strength_factors.empty()) out << ',' << query.strength_factors[i];
    out << "\n";
  }
  return out.str();
}

}  // namespace adit::core
