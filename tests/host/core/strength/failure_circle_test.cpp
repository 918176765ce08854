#include "core/strength/envelope_curve.h"
#include "core/strength/failure_circle.h"

#include "test_envelopes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit::core;
using namespace adit::core::test;

// The numerical radius is a root found to about 50 bits; 1e-12 relative
// leaves room for the rounding in f itself.
constexpr double kRelative = 1e-12;

TEST_CASE("the numerical failure circle reproduces the Mohr-Coulomb closed form") {
  const LinearEnvelope line(false, true);
  for (double p : {-17.0, -10.0, -1.0, 0.0, 0.5, 3.0, 22.5, 100.0, 1e4}) {
    const double expected = 5.0 * std::sqrt(3.0) + 0.5 * p;  // c cos(phi) + p sin(phi)
    CHECK(failure_circle_radius_numerical(line, p) == Approx(expected).epsilon(kRelative));
  }
}

TEST_CASE("the failure circle satisfies p + S = f(p - S) for a curved envelope") {
  const GriffithEnvelope griffith;
  for (double p : {-0.9, 0.0, 0.5, 1.0, 2.0, 9.0, 250.0}) {
    const double expected = p >= 1.0 ? 2.0 * std::sqrt(p) : p + 1.0;
    const double s = failure_circle_radius_numerical(griffith, p);
    CHECK(s == Approx(expected).epsilon(1e-10));
    // Below p = 1 the circle meets the vertical part of the envelope at
    // sigma3 = -1, where sigma1 = f(sigma3) does not hold.
    if (p > 1.0) CHECK(griffith.sigma1_at_failure(p - s) == Approx(p + s).epsilon(1e-12));
  }
}

TEST_CASE("a circle limited by a tensile cutoff stops at the end of the envelope") {
  const CutoffEnvelope cutoff;
  // The cutoff governs where p + 2 < 5 sqrt(3) + p / 2, i.e. p < 10 sqrt(3) - 4 = 13.32.
  for (double p : {-1.5, 0.0, 3.0, 13.0, 14.0, 40.0}) {
    const double expected = std::min(5.0 * std::sqrt(3.0) + 0.5 * p, p + 2.0);
    CHECK(failure_circle_radius_numerical(cutoff, p) == Approx(expected).epsilon(kRelative));
  }
  // On the cutoff itself no circle fits (and the search must still end):
  // 0 up to the rounding of p - S at p = -2, a few 1e-16.
  CHECK(failure_circle_radius_numerical(cutoff, -2.0) == Approx(0.0).margin(1e-14));
}

TEST_CASE("a criterion continued below its apex still gives the touching circle") {
  const LinearEnvelope bare(false, false);
  CHECK(failure_circle_radius_numerical(bare, 10.0) == Approx(5.0 * std::sqrt(3.0) + 5.0).epsilon(kRelative));
}

TEST_CASE("the closed form is used when the envelope offers one") {
  const LinearEnvelope line(true, true);
  CHECK(failure_circle_radius(line, 22.5) == 5.0 * std::sqrt(3.0) + 0.5 * 22.5);
}

TEST_CASE("hydrostatic states at or beyond the apex have no failure circle") {
  const LinearEnvelope line(false, true);
  CHECK(failure_circle_radius_numerical(line, -20.0) == 0.0);
  CHECK(failure_circle_radius_numerical(line, LinearEnvelope::apex()) == Approx(0.0).margin(1e-12));
}

TEST_CASE("NaN, infinite strength and broken criteria give explicit answers") {
  const LinearEnvelope line(false, true);
  CHECK(std::isnan(failure_circle_radius(line, kNaN)));
  CHECK(std::isnan(failure_circle_radius_numerical(line, std::numeric_limits<double>::infinity())));
  CHECK(std::isinf(failure_circle_radius_numerical(UnbreakableEnvelope(), 5.0)));
  CHECK(std::isnan(failure_circle_radius_numerical(DecreasingEnvelope(), 5.0)));
}

TEST_CASE("the tensile limit and the plotted envelope start at the apex or the cutoff") {
  CHECK(tensile_limit(LinearEnvelope(false, true)) == Approx(LinearEnvelope::apex()).epsilon(1e-14));
  // Continued below the apex, f < sigma3 there: the limit is still the apex.
  CHECK(tensile_limit(LinearEnvelope(false, false)) == Approx(LinearEnvelope::apex()).epsilon(1e-14));
  CHECK(tensile_limit(CutoffEnvelope()) == Approx(-2.0).epsilon(1e-14));
  CHECK(tensile_limit(GriffithEnvelope()) == Approx(-1.0).epsilon(1e-14));

  const EnvelopeCurve curve = envelope_curve(CutoffEnvelope(), 30.0, 33);
  REQUIRE(curve.sigma3.size() == 33);
  CHECK(curve.sigma3.front() == Approx(-2.0));
  CHECK(curve.sigma3.back() == 30.0);
  CHECK(curve.sigma1[16] == Approx(LinearEnvelope::q() + 3.0 * curve.sigma3[16]));

  // Mohr circles of sigma1 = 40, sigma3 = 5: centre 22.5, radius 17.5,
  // failure radius 5 sqrt(3) + 11.25.
  const MohrCircles circles = mohr_circles(LinearEnvelope(false, true), 5.0, 40.0);
  CHECK(circles.centre == 22.5);
  CHECK(circles.radius == 17.5);
  CHECK(circles.failure_radius == Approx(5.0 * std::sqrt(3.0) + 11.25).epsilon(kRelative));
}
