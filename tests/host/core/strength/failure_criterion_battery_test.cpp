// The failure-criterion conformance battery (host/core/conformance/
// failure_criterion_battery.cpp) against criteria written here: a correct one
// passes every check, and each way of breaking the contract fails the check
// that describes it.
#include "core/conformance/battery.h"
#include "core/conformance/conformance_runner.h"

#include "report_queries.h"
#include "test_envelopes.h"

#include <adit/failure_criterion.h>

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace adit;
using namespace adit::core;
using namespace adit::core::conformance;
using adit::core::test::failures;

namespace {

enum class Flaw {
  None, AcceptsAnything, Decreasing, WrongClosedForm, Crashes,
  // Of the sigma2 form (a cone, test::ConeEnvelope):
  ConeNone, ConeNaNMargin, ConeOffCompression, ConeReentrant
};

bool is_cone(Flaw flaw) {
  return flaw == Flaw::ConeNone || flaw == Flaw::ConeNaNMargin || flaw == Flaw::ConeOffCompression ||
         flaw == Flaw::ConeReentrant;
}

// The cone of test_envelopes.h, broken as asked.
class TestCone : public PolyaxialEnvelope {
 public:
  explicit TestCone(Flaw flaw) : flaw_(flaw) {}
  double sigma1_at_failure(double sigma3) const override {
    const double s1 = cone_.sigma1_at_failure(sigma3);
    return flaw_ == Flaw::ConeOffCompression ? sigma3 + 1.05 * (s1 - sigma3) : s1;
  }
  double failure_margin(double s1, double s2, double s3) const override {
    const double m = cone_.failure_margin(s1, s2, s3);
    if (flaw_ == Flaw::ConeNaNMargin && s2 > 0.5 * (s1 + s3)) return test::kNaN;
    // Well beyond the cone (margin over k / 2), "safe" again: a second
    // crossing along a path, past where the host's checks near it look.
    if (flaw_ == Flaw::ConeReentrant && m > 0.5 * test::ConeEnvelope::k) return -m;
    return m;
  }

 private:
  test::ConeEnvelope cone_;
  Flaw flaw_;
};

class TestEnvelope : public FailureEnvelope {
 public:
  TestEnvelope(double cohesion, Flaw flaw) : cohesion_(cohesion), flaw_(flaw) {}
  // Mohr-Coulomb with phi = 30 deg: q = 2 c sqrt(3), k = 3.
  double sigma1_at_failure(double sigma3) const override {
    // _Exit rather than abort: Catch's own signal handler would report the
    // child's abort as a failure of this test.
    if (flaw_ == Flaw::Crashes) std::_Exit(3);
    if (flaw_ == Flaw::Decreasing) return 2.0 * cohesion_ * std::sqrt(3.0) - 0.5 * sigma3;
    if (sigma3 < -cohesion_ * std::sqrt(3.0)) return test::kNaN;
    return 2.0 * cohesion_ * std::sqrt(3.0) + 3.0 * sigma3;
  }
  std::optional<double> max_shear_at_mean(double p) const override {
    if (flaw_ != Flaw::WrongClosedForm) return std::nullopt;
    return 1.1 * (0.5 * cohesion_ * std::sqrt(3.0) + 0.5 * p);
  }

 private:
  double cohesion_;
  Flaw flaw_;
};

class TestCriterion : public FailureCriterion {
 public:
  explicit TestCriterion(Flaw flaw) : flaw_(flaw) {}
  std::string id() const override { return "test-criterion"; }
  std::string name() const override { return "Test criterion"; }
  std::vector<ParamDesc> parameters() const override {
    ParamDesc c;
    c.name = "cohesion";
    c.default_value = 10.0;
    c.min = 0.5;
    c.max = 100.0;
    c.unit = "MPa";
    c.help = "Cohesion.";
    return {c};
  }
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override {
    const double c = params.has("cohesion") ? params.real("cohesion") : 10.0;
    if (flaw_ != Flaw::AcceptsAnything && !(c >= 0.5 && c <= 100.0))
      throw Error("parameter 'cohesion' out of range");
    if (is_cone(flaw_)) return std::make_unique<TestCone>(flaw_);
    return std::make_unique<TestEnvelope>(c, flaw_);
  }

 private:
  Flaw flaw_;
};

Report run_battery(Flaw flaw) {
  const std::vector<Battery> batteries = batteries_for(Kind::FailureCriterion);
  REQUIRE(batteries.size() == 1);
  Report report;
  batteries[0].run([flaw] { return std::make_shared<TestCriterion>(flaw); }, BatteryContext{}, report);
  return report;
}

bool failed(const Report& report, const std::string& check_part) {
  for (const CheckResult& r : report.results())
    if (!r.passed && r.check.find(check_part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("a correct criterion passes the whole battery") {
  const Report report = run_battery(Flaw::None);
  INFO(failures(report));
  CHECK(report.failed() == 0);
  CHECK(report.passed() >= 10);
}

TEST_CASE("a criterion accepting out-of-range values fails the range check") {
  const Report report = run_battery(Flaw::AcceptsAnything);
  CHECK(failed(report, "out of range are refused"));
  CHECK(report.failed() == 1);
}

TEST_CASE("a decreasing envelope fails the monotonicity check") {
  CHECK(failed(run_battery(Flaw::Decreasing), "non-decreasing"));
}

TEST_CASE("a wrong closed-form failure circle is caught") {
  const Report report = run_battery(Flaw::WrongClosedForm);
  CHECK(failed(report, "closed-form failure circle agrees"));
  CHECK(failed(report, "SF = 1 on the envelope"));
}

TEST_CASE("a criterion that ends the process fails a check instead of ending the run") {
  CHECK(failed(run_battery(Flaw::Crashes), "without crashing"));
}

TEST_CASE("a correct sigma2-dependent criterion passes the whole battery, its margin checked too") {
  const Report report = run_battery(Flaw::ConeNone);
  INFO(failures(report));
  CHECK(report.failed() == 0);
  bool margin_checked = false;
  for (const CheckResult& r : report.results())
    margin_checked = margin_checked || r.check.find("polyaxial: SF = 1 on the envelope") != std::string::npos;
  CHECK(margin_checked);
}

TEST_CASE("each way of breaking the sigma2 form fails the check that describes it") {
  CHECK(failed(run_battery(Flaw::ConeNaNMargin), "failure_margin is defined"));
  CHECK(failed(run_battery(Flaw::ConeOffCompression), "failure_margin is 0 on sigma1_at_failure"));
  const Report reentrant = run_battery(Flaw::ConeReentrant);
  CHECK(failed(reentrant, "changes sign once"));
  CHECK_FALSE(failed(reentrant, "failure_margin is 0 on sigma1_at_failure"));
}

TEST_CASE("the shipped criteria pass the whole conformance run") {
  for (const char* name : {"mohr_coulomb", "hoek_brown", "generalized_hoek_brown", "drucker_prager"}) {
    const std::string path = std::string(ADIT_BUILD_PLUGIN_DIR) + "/" + name + ".so";
    const ConformanceRun run = run_conformance(path);
    INFO(path << "\n" << failures(run.report));
    CHECK(run.library.loaded);
    CHECK(run.report.failed() == 0);
    CHECK(failed(run.report, "failure criterion") == false);
    // The battery ran: its checks are in the report.
    bool battery_ran = false;
    for (const CheckResult& r : run.report.results())
      battery_ran = battery_ran || r.check.find("SF = 1 on the envelope") != std::string::npos;
    CHECK(battery_ran);
  }
}
