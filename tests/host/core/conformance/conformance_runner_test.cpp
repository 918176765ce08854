// The conformance run on a good plugin (every check passes), on a faulty one
// (each broken contract fails, crashes included) and on a refused one.
#include "core/conformance/conformance_runner.h"

#include "report_queries.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace adit::core::conformance;
using adit::core::test::failures;
using adit::core::test::find_check;

TEST_CASE("the good fixture passes every check, including the importer battery") {
  ConformanceRun run = run_conformance(GOOD_PLUGIN);
  INFO(failures(run.report));
  CHECK(run.library.loaded);
  CHECK(run.report.failed() == 0);
  // The generic checks, then per extension 4 bad-input checks and, for the
  // built-in OBJ sample, reading, determinism and 3 truncations.
  CHECK(find_check(run.report, "importer .obj: an empty file gives adit::Error naming it"));
  CHECK(find_check(run.report, "importer .obj: OBJ tetrahedron reads the same twice"));
  CHECK(find_check(run.report, "importer .obj: OBJ tetrahedron cut to 50% gives adit::Error or valid data"));
  CHECK(run.report.passed() >= 20);
}

TEST_CASE("the faulty fixture fails each contract it breaks") {
  ConformanceRun run = run_conformance(FAULTY_PLUGIN);
  REQUIRE(run.library.loaded);
  const Report& report = run.report;
  auto failed_with = [&](const std::string& check, const std::string& detail) {
    const CheckResult* r = find_check(report, check);
    INFO(check);
    REQUIRE(r);
    CHECK_FALSE(r->passed);
    CHECK_THAT(r->detail, Catch::Contains(detail));
  };
  failed_with("importer .obj: a missing file gives adit::Error naming it", "threw a non-Adit exception: could not open");
  failed_with("importer .obj: an empty file gives adit::Error naming it", "crashed (signal 11");
  failed_with("importer .obj: random bytes give adit::Error naming the file", "read it without an error");
  failed_with("importer .obj: random words give adit::Error or valid data", "triangle 0 uses vertex 99 of 3");
  failed_with("importer .obj: OBJ tetrahedron reads the same twice", "the second read gave surface #0 differs");
  const bool a_cut_failed = std::any_of(report.results().begin(), report.results().end(), [](const CheckResult& r) {
    return !r.passed && r.check.find("OBJ tetrahedron cut to") != std::string::npos &&
           r.detail.find("is not finite") != std::string::npos;
  });
  CHECK(a_cut_failed);
  failed_with("parameters: min <= max and the default lies within", "parameter 'ratio'");
  failed_with("parameters: a choice lists its choices, the default among them", "parameter 'style'");
  failed_with("parameters: each has help text", "parameter 'style'");
  // Checks it does satisfy still pass.
  for (const char* check : {"generic: name is not empty",
                            "importer .obj: OBJ tetrahedron reads with valid indices and finite coordinates"}) {
    const CheckResult* r = find_check(report, check);
    INFO(check);
    REQUIRE(r);
    CHECK(r->passed);
  }
  CHECK(report.failed() >= 8);
}

TEST_CASE("a library refused by the handshake fails one check and nothing of it runs") {
  ConformanceRun run = run_conformance(LAYOUT_PLUGIN);
  CHECK_FALSE(run.library.loaded);
  REQUIRE(run.report.results().size() == 1);
  CHECK_FALSE(run.report.results()[0].passed);
  CHECK_THAT(run.report.results()[0].detail, Catch::Contains("data layout differs"));
}
