// The host's solver conformance battery (host/core/conformance/
// solver_battery.cpp) run on the BEM solver: every check must pass.
#include "bem_solver.h"

#include "core/conformance/battery.h"

#include <catch2/catch.hpp>

namespace adit::bem {
namespace {

TEST_CASE("the BEM solver passes the solver conformance battery") {
  const std::vector<core::conformance::Battery> batteries = core::conformance::batteries_for(Kind::Solver);
  REQUIRE(batteries.size() == 1);
  core::conformance::Report report;
  report.set_component("adit.solver.bem");
  batteries[0].run([] { return std::make_shared<BemSolver>(); }, {}, report);
  for (const core::conformance::CheckResult& r : report.results()) {
    CAPTURE(r.check, r.detail);
    CHECK(r.passed);
  }
  CHECK(report.passed() >= 8);
  CHECK(report.failed() == 0);
}

}  // namespace
}  // namespace adit::bem
