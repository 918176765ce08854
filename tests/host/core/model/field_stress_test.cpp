// The far-field stress of the model file as the SDK's tensor, checked
// against an independent construction with Eigen rotations.
#include "core/model/field_stress.h"

#include <adit/error.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Direction (east, north, up) of trend t, plunge p by rotating north: first
// down about the east axis by p, then clockwise seen from above by t.
Eigen::Vector3d direction_by_rotation(double trend_deg, double plunge_deg) {
  const double t = trend_deg * kPi / 180, p = plunge_deg * kPi / 180;
  return Eigen::AngleAxisd(-t, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-p, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitY();
}

Eigen::Matrix3d matrix(const StressTensor& s) {
  Eigen::Matrix3d m;
  m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return m;
}

FieldStressSpec principal(double m1, double t1, double p1, double m2, double t2, double p2,
                          double m3, double t3, double p3) {
  FieldStressSpec spec;
  spec.form = FieldStressSpec::Form::Principal;
  spec.principal = {PrincipalStress{m1, t1, p1}, PrincipalStress{m2, t2, p2},
                    PrincipalStress{m3, t3, p3}};
  return spec;
}

using D = WorldDirection;

}  // namespace

TEST_CASE("principal stresses along the axes give a diagonal tensor", "[field_stress]") {
  // sigma1 east, sigma2 north, sigma3 vertical (plunge 90).
  const FieldStress f = to_field_stress(principal(30, 90, 0, 20, 0, 0, 10, 0, 90), Axes{});
  const StressTensor expected{30, 20, 10, 0, 0, 0};
  for (int i = 0; i < 6; ++i) CHECK(f.stress[i] == Approx(expected[i]).margin(1e-12));
  CHECK_FALSE(f.gravitational);
}

TEST_CASE("inclined principal stresses match an independent rotation", "[field_stress]") {
  // A general orthonormal triad: sigma1 trend 30 plunge 20; sigma2 and
  // sigma3 completed by rotation, then read back as trend and plunge.
  const Eigen::Vector3d d1 = direction_by_rotation(30, 20);
  const Eigen::Vector3d d2 = Eigen::AngleAxisd(0.7, d1) * d1.unitOrthogonal();
  const Eigen::Vector3d d3 = d1.cross(d2);
  auto trend_plunge = [](Eigen::Vector3d d) {
    if (d.z() > 0) d = -d;
    double trend = std::atan2(d.x(), d.y()) * 180 / kPi;
    if (trend < 0) trend += 360;
    return std::pair<double, double>{trend, std::asin(-d.z()) * 180 / kPi};
  };
  auto [t1, p1] = trend_plunge(d1);
  auto [t2, p2] = trend_plunge(d2);
  auto [t3, p3] = trend_plunge(d3);
  CHECK(t1 == Approx(30));
  CHECK(p1 == Approx(20));

  const Eigen::Vector3d magnitudes(45, 25, 12);
  Eigen::Matrix3d R;
  R << d1, d2, d3;
  const Eigen::Matrix3d expected = R * magnitudes.asDiagonal() * R.transpose();

  const FieldStress f =
      to_field_stress(principal(45, t1, p1, 25, t2, p2, 12, t3, p3), Axes{});
  // Round-off of a few trig evaluations on 45 MPa: 1e-10 MPa is ample.
  CHECK((matrix(f.stress) - expected).cwiseAbs().maxCoeff() < 1e-10);

  // And its eigen-decomposition gives back the magnitudes.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(matrix(f.stress));
  CHECK(eig.eigenvalues()(0) == Approx(12));
  CHECK(eig.eigenvalues()(1) == Approx(25));
  CHECK(eig.eigenvalues()(2) == Approx(45));
}

TEST_CASE("principal stresses in a north-east-down model frame", "[field_stress]") {
  const Axes ned{{D::North, D::East, D::Down}};
  // sigma1 north, sigma2 east, sigma3 vertical: diagonal (30, 20, 10) in NED.
  const FieldStress f = to_field_stress(principal(30, 0, 0, 20, 90, 0, 10, 0, 90), ned);
  const StressTensor expected{30, 20, 10, 0, 0, 0};
  for (int i = 0; i < 6; ++i) CHECK(f.stress[i] == Approx(expected[i]).margin(1e-12));

  // A tilted sigma1 (trend 90 = east = model y, plunge 30 = towards +z down).
  const FieldStress g = to_field_stress(principal(30, 90, 30, 20, 270, 60, 10, 0, 0), ned);
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  // sigma1 along (0, c, s), sigma2 along (0, -s, c), sigma3 along (1, 0, 0).
  CHECK(g.stress[0] == Approx(10));
  CHECK(g.stress[1] == Approx(30 * c * c + 20 * s * s));
  CHECK(g.stress[2] == Approx(30 * s * s + 20 * c * c));
  CHECK(g.stress[4] == Approx(30 * c * s - 20 * s * c));
  CHECK(g.stress[3] == Approx(0).margin(1e-12));
  CHECK(g.stress[5] == Approx(0).margin(1e-12));
}

TEST_CASE("non-perpendicular principal directions are refused with the key", "[field_stress]") {
  try {
    to_field_stress(principal(30, 90, 0, 20, 80, 0, 10, 0, 90), Axes{});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("field_stress.sigma2") != std::string::npos);
  }
  // One degree off from rounding is accepted.
  CHECK_NOTHROW(to_field_stress(principal(30, 91, 0, 20, 0, 0, 10, 0, 90), Axes{}));
}

TEST_CASE("components pass through unchanged", "[field_stress]") {
  FieldStressSpec spec;
  spec.components = {1, 2, 3, 4, 5, 6};
  CHECK(to_field_stress(spec, Axes{}).stress == spec.components);
}

TEST_CASE("gravity from unit weight and horizontal ratios", "[field_stress]") {
  FieldStressSpec spec;
  GravitySpec g;
  g.reference_elevation = 250;
  g.unit_weight = 0.027;
  g.k = {1.5, 0.8};
  g.k_trend = 90;  // k1 acts east-west: model x
  spec.gravity = g;
  const FieldStress f = to_field_stress(spec, Axes{});
  CHECK(f.gravitational);
  CHECK(f.reference_elevation == 250);
  CHECK(f.gradient[0] == Approx(1.5 * 0.027));
  CHECK(f.gradient[1] == Approx(0.8 * 0.027));
  CHECK(f.gradient[2] == Approx(0.027));
  for (int i = 3; i < 6; ++i) CHECK(f.gradient[i] == Approx(0).margin(1e-15));

  // An explicit gradient passes through.
  spec.gravity->form = GravitySpec::Form::Gradient;
  spec.gravity->gradient = {0.01, 0.02, 0.03, 0, 0, 0.001};
  CHECK(to_field_stress(spec, Axes{}).gradient == spec.gravity->gradient);

  // The SDK measures depth along -z: a z=down model cannot say that.
  try {
    to_field_stress(spec, Axes{{D::North, D::East, D::Down}});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("field_stress.gravity") != std::string::npos);
  }
}
