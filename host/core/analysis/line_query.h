// Stresses, displacements and strength factors sampled at points: `adit probe`
// (--points or --line) and the desktop program's Analysis > Line query share
// this, so both write the same CSV columns from the same evaluation.
#pragma once

#include "core/strength/material_strength.h"

#include <adit/progress.h>
#include <adit/solver.h>

#include <string>
#include <vector>

namespace adit::core {

// `samples` points evenly spaced from a to b, both ends included. Throws
// adit::Error when samples is under 2 or the ends are the same point.
std::vector<Vec3> line_points(const Vec3& a, const Vec3& b, int samples);

struct PointQuery {
  std::vector<Vec3> points;
  std::vector<PointResult> results;
  std::vector<double> strength_factors;  // empty without a failure criterion
  bool along_line = false;               // points run from points.front(): a distance column
};

// Evaluates the solution at the points; `source` is what a strength factor
// error names (the points file, or "--line").
PointQuery query_points(const Solution& solution, std::vector<Vec3> points,
                        const MaterialStrength* strength, const std::string& source,
                        Progress& progress);

// The value names query_value knows, in CSV column order after x,y,z:
// sxx..szx, s1..s3 (compression positive, s1 >= s2 >= s3), ux..uz and,
// with a criterion, strength_factor.
std::vector<std::string> query_fields(const PointQuery& query);
std::string query_field_unit(const std::string& field);  // "MPa", "m" or ""
// The field at point i; NaN inside an opening. Throws adit::Error for an
// unknown field, naming the known ones.
double query_value(const PointQuery& query, std::size_t i, const std::string& field);
// Distance of point i from the first point.
double query_distance(const PointQuery& query, std::size_t i);

// [distance,]x,y,z, the fields, inside (1 and no values inside an opening).
std::string query_csv(const PointQuery& query);

}  // namespace adit::core
