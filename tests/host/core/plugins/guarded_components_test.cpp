// The host-side proxies: every object the registry hands out, and every
// object those return, turns a plugin's standard exception into a host-made
// adit::Error naming the component, and holds its library loaded.
#include "test_folders.h"

#include "core/plugins/guarded_components.h"
#include "core/plugins/guarded_results.h"
#include "core/plugins/plugin_registry.h"

#include <adit/error.h>
#include <adit/failure_criterion.h>
#include <adit/solver.h>

#include <catch2/catch.hpp>

using adit::core::PluginRegistry;
using namespace adit::test;

namespace {

// A private copy of the fixture, so only this test's objects hold it mapped.
struct PrivateCopy {
  TemporaryFolder folder;
  std::string path = folder.file("faulty_results_copy.so");
  PrivateCopy() { copy_file(std::string(ADIT_RESULTS_FIXTURE_DIR) + "/faulty_results_plugin.so", path); }
};

}  // namespace

TEST_CASE("a solution's calls are guarded: plugin exceptions become errors naming the solver") {
  PrivateCopy copy;
  PluginRegistry registry({copy.folder.path()});
  registry.rescan();
  const auto solver = registry.create<adit::Solver>("test.solver.faulty");
  adit::SilentProgress progress;
  std::unique_ptr<adit::Solution> solution = solver->solve({}, {}, progress);
  REQUIRE(solution);
  CHECK(dynamic_cast<adit::core::GuardedSolution*>(solution.get()));
  CHECK(solution->wall_results().at(0).name == "wall");
  CHECK(solution->stats().method == "faulty");
  CHECK_THROWS_MATCHES(solution->evaluate({{0, 0, 0}}, progress), adit::Error,
                       Catch::Message("'test.solver.faulty' failed: evaluate broke"));
  CHECK_THROWS_MATCHES(solution->set_field_stress({}), adit::Error,
                       Catch::Message("'test.solver.faulty' failed: superposition broke"));
  // A wrong number of results is caught at the boundary too.
  CHECK_THROWS_WITH(solution->evaluate({{0, 0, 0}, {1, 0, 0}}, progress),
                    "'test.solver.faulty' returned 0 results for 2 points");
}

TEST_CASE("a solution keeps its library loaded after the solver and the registry are gone") {
  PrivateCopy copy;
  std::unique_ptr<adit::Solution> solution;
  {
    PluginRegistry registry({copy.folder.path()});
    registry.rescan();
    adit::SilentProgress progress;
    solution = registry.create<adit::Solver>("test.solver.faulty")->solve({}, {}, progress);
  }
  CHECK(is_mapped(copy.path));
  CHECK(solution->stats().method == "faulty");  // plugin code, still there
  solution.reset();
  CHECK_FALSE(is_mapped(copy.path));
}

TEST_CASE("an envelope's calls are guarded, it keeps its library, and a polyaxial one stays polyaxial") {
  PrivateCopy copy;
  std::unique_ptr<adit::FailureEnvelope> plain, polyaxial;
  {
    PluginRegistry registry({copy.folder.path()});
    registry.rescan();
    plain = registry.create<adit::FailureCriterion>("test.failure_criterion.faulty")->configure({});
    polyaxial = registry.create<adit::FailureCriterion>("test.failure_criterion.mean_stress")->configure({});
  }
  REQUIRE(plain);
  REQUIRE(polyaxial);
  CHECK(plain->sigma1_at_failure(2.0) == 16.0);
  CHECK_FALSE(plain->max_shear_at_mean(5.0));
  CHECK_THROWS_MATCHES(plain->sigma1_at_failure(-1.0), adit::Error,
                       Catch::Message("'test.failure_criterion.faulty' failed: tension broke"));
  CHECK_FALSE(dynamic_cast<const adit::PolyaxialEnvelope*>(plain.get()));

  const auto* by_three = dynamic_cast<const adit::PolyaxialEnvelope*>(polyaxial.get());
  REQUIRE(by_three);  // the host finds the sigma2 form through the proxy
  CHECK(by_three->failure_margin(60.0, 30.0, 0.0) == 0.0);
  CHECK(by_three->failure_margin(60.0, 0.0, 0.0) == -10.0);
  CHECK_THROWS_MATCHES(by_three->failure_margin(60.0, -1.0, -2.0), adit::Error,
                       Catch::Message("'test.failure_criterion.mean_stress' failed: margin broke"));
  CHECK(is_mapped(copy.path));
  plain.reset();
  polyaxial.reset();
  CHECK_FALSE(is_mapped(copy.path));
}

TEST_CASE("components from the registry are proxies, and only conformance gets the plugin's own object") {
  PluginRegistry registry({ADIT_RESULTS_FIXTURE_DIR});
  registry.rescan();
  const auto guarded = registry.create_component("test.solver.faulty", adit::Kind::Solver);
  CHECK(dynamic_cast<adit::core::GuardedSolver*>(guarded.get()));
  CHECK(guarded->name() == "Faulty solver");
  const auto own = registry.create_unguarded("test.solver.faulty", adit::Kind::Solver);
  CHECK_FALSE(dynamic_cast<adit::core::GuardedSolver*>(own.get()));
  CHECK(own->id() == "test.solver.faulty");
}
