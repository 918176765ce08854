// The interpolator battery through `run_conformance`: a faulty fixture fails
// each check it breaks, with the reason; shipped interpolators pass all.
#include "core/conformance/conformance_runner.h"

#include "report_queries.h"

#include <catch2/catch.hpp>

using namespace adit::core::conformance;
using adit::core::test::failures;
using adit::core::test::find_check;

TEST_CASE("the interpolator battery fails a faulty interpolator on each broken contract") {
  const ConformanceRun run = run_conformance(FAULTY_INTERPOLATOR);
  REQUIRE(run.library.loaded);
  auto failed_with = [&](const std::string& check, const std::string& detail) {
    INFO(check);
    const CheckResult* r = find_check(run.report, check);
    REQUIRE(r);
    CHECK_FALSE(r->passed);
    CHECK_THAT(r->detail, Catch::Contains(detail));
  };
  failed_with("interpolator: exact() holds: reproduces the data at the data points", "error 0.001");
  failed_with("interpolator: reproduces a constant field in and around the data", "error");
  failed_with("interpolator: finite everywhere, from the data to three times its box", "nan");
  failed_with("interpolator: deterministic (two fits of the same data agree bit for bit)", "two fits differ");
  failed_with("interpolator: coinciding points are refused with an adit::Error naming both indices",
              "accepted points 7 and 23");
  failed_with("interpolator: more points than values gives an adit::Error", "accepted 80 points with 79 values");
  failed_with("interpolator: a cancelled Progress stops fit() with Cancelled", "finished although");
  const CheckResult* fits = find_check(run.report, "interpolator: fits 80 scattered points with the default parameters");
  REQUIRE(fits);
  CHECK(fits->passed);
}

TEST_CASE("the shipped interpolators pass the interpolator battery") {
  for (const char* plugin : {HARDY_MULTIQUADRIC, DELAUNAY_LINEAR, SHEPARD}) {
    INFO(plugin);
    const ConformanceRun run = run_conformance(plugin);
    INFO(failures(run.report));
    REQUIRE(run.library.loaded);
    CHECK(run.report.failed() == 0);
    const bool linear_checked =
        find_check(run.report, "interpolator: reproduces a linear field inside the data") != nullptr;
    CHECK(linear_checked);  // each of these has a component that reproduces linear fields
    CHECK(find_check(run.report, "interpolator: exact() holds at mine coordinates (6.9e6 m northing)"));
  }
}
