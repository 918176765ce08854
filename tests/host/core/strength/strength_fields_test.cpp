#include "core/strength/strength_fields.h"

#include "test_envelopes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

namespace {

// A tensor with principal stresses (s1, s2, s3) about axes rotated 30 deg
// about z, then 40 deg about x: the field helper must undo the rotation.
std::array<double, 6> rotated_tensor(double s1, double s2, double s3) {
  const double a = 30.0 * kPi / 180.0, b = 40.0 * kPi / 180.0;
  const double rz[3][3] = {{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}};
  const double rx[3][3] = {{1, 0, 0}, {0, std::cos(b), -std::sin(b)}, {0, std::sin(b), std::cos(b)}};
  double r[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += rx[i][k] * rz[k][j];
  const double d[3] = {s1, s2, s3};
  double t[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) t[i][j] += r[i][k] * d[k] * r[j][k];
  return {t[0][0], t[1][1], t[2][2], t[0][1], t[1][2], t[2][0]};
}

Field tensor_field(const std::vector<std::array<double, 6>>& tensors) {
  Field f;
  f.name = "stress";
  f.kind = FieldKind::SymTensor;
  for (const auto& t : tensors) f.values.insert(f.values.end(), t.begin(), t.end());
  return f;
}

Field scalar_field(const std::string& name, std::vector<double> values) {
  Field f;
  f.name = name;
  f.values = std::move(values);
  return f;
}

}  // namespace

TEST_CASE("strength factor from a stress tensor field, compression positive") {
  FieldSet fields;
  std::array<double, 6> broken = rotated_tensor(40.0, 20.0, 5.0);
  broken[4] = kNaN;
  fields.set(tensor_field({rotated_tensor(40.0, 20.0, 5.0), rotated_tensor(-1.0, -2.0, -30.0), broken}));
  add_strength_factor(fields, LinearEnvelope(false, true), StrengthMethod::ShearRatio);
  const Field* sf = fields.find(kStrengthFactorField);
  REQUIRE(sf);
  REQUIRE(sf->size() == 3);
  CHECK(sf->kind == FieldKind::Scalar);
  // Same state as the scalar test: 1.1377288021625364. The trigonometric
  // principal stresses lose a few digits to the rotation: 1e-9.
  CHECK(sf->values[0] == Approx(1.1377288021625364).epsilon(1e-9));
  CHECK(sf->values[1] == 0.0);  // sigma3 = -30 is beyond the apex -17.3
  CHECK(std::isnan(sf->values[2]));  // a NaN component: no principal stresses
}

TEST_CASE("strength factor from sigma1 and sigma3 fields, with the ceiling and NaN") {
  FieldSet fields;
  fields.set(scalar_field("sigma1", {40.0, 7.0, kNaN}));
  fields.set(scalar_field("sigma3", {5.0, 7.0, 1.0}));
  StrengthOptions options;
  options.method = StrengthMethod::ShearRatio;
  options.ceiling = 50.0;
  add_strength_factor(fields, LinearEnvelope(true, true), options);
  const Field& sf = *fields.find(kStrengthFactorField);
  CHECK(sf.values[0] == Approx(1.1377288021625364).epsilon(1e-12));
  CHECK(sf.values[1] == 50.0);  // no shear: +inf stored as the ceiling
  CHECK(std::isnan(sf.values[2]));
}

TEST_CASE("a second call replaces the field instead of adding another") {
  FieldSet fields;
  fields.set(scalar_field("sigma1", {40.0}));
  fields.set(scalar_field("sigma3", {5.0}));
  add_strength_factor(fields, LinearEnvelope(true, true), StrengthMethod::ShearRatio);
  add_strength_factor(fields, LinearEnvelope(true, true), StrengthMethod::StressRatio);
  CHECK(fields.fields.size() == 3);
  CHECK(fields.find(kStrengthFactorField)->values[0] == Approx(1.2410254037844386).epsilon(1e-12));
}

TEST_CASE("grid points inside an opening get NaN") {
  Grid3D grid;
  grid.name = "section";
  grid.dims = {3, 1, 1};
  grid.mask = {0, 1, 0};
  grid.fields.set(tensor_field({rotated_tensor(40, 20, 5), rotated_tensor(40, 20, 5), rotated_tensor(40, 20, 5)}));
  StrengthOptions shear;
  shear.method = StrengthMethod::ShearRatio;
  add_strength_factor(grid, LinearEnvelope(true, true), shear);
  const Field& sf = *grid.fields.find(kStrengthFactorField);
  CHECK(sf.values[0] == Approx(1.1377288021625364).epsilon(1e-9));
  CHECK(std::isnan(sf.values[1]));
  CHECK(sf.values[2] == Approx(sf.values[0]));

  grid.dims = {4, 1, 1};
  CHECK_THROWS_WITH(add_strength_factor(grid, LinearEnvelope(true, true)),
                    Catch::Contains("grid 'section'") && Catch::Contains("4 grid points"));
}

TEST_CASE("walls get the field where they carry stresses") {
  TriangleSurface wall;
  wall.name = "drift";
  wall.point_fields.set(scalar_field("sigma1", {40.0, 20.0}));
  wall.point_fields.set(scalar_field("sigma3", {5.0, 0.0}));
  add_strength_factor(wall, LinearEnvelope(true, true));
  CHECK(wall.point_fields.find(kStrengthFactorField));
  CHECK_FALSE(wall.cell_fields.find(kStrengthFactorField));

  TriangleSurface bare;
  bare.name = "raise";
  CHECK_THROWS_WITH(add_strength_factor(bare, LinearEnvelope(true, true)), Catch::Contains("surface 'raise'"));
}

TEST_CASE("missing and malformed stress fields are refused, naming the field") {
  FieldSet fields;
  CHECK_THROWS_WITH(add_strength_factor(fields, LinearEnvelope(true, true), StrengthMethod::ShearRatio),
                    Catch::Contains("'stress'"));
  fields.set(scalar_field("stress", {1, 2, 3}));
  CHECK_THROWS_WITH(add_strength_factor(fields, LinearEnvelope(true, true), StrengthMethod::ShearRatio),
                    Catch::Contains("'stress'") && Catch::Contains("tensor"));
  FieldSet uneven;
  uneven.set(scalar_field("sigma1", {1, 2}));
  uneven.set(scalar_field("sigma3", {1}));
  CHECK_THROWS_WITH(add_strength_factor(uneven, LinearEnvelope(true, true), StrengthMethod::ShearRatio),
                    Catch::Contains("differ in length"));
}
