// The marker of the plugin call in progress, which the crash and Ctrl+C
// handlers read: set for exactly the duration of a guarded call, nested
// calls restore the outer one, and another thread's call is found too.
#include "core/plugins/plugin_call_marker.h"
#include "core/plugins/crash_report.h"
#include "core/plugins/guarded_object.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <thread>

using namespace adit::core;

namespace {

// A host-made object standing in for a plugin's.
struct Probe {
  std::string running() const {
    char text[512];
    return describe_running_plugin(text, sizeof text) ? std::string(text) : std::string("(none)");
  }
};

}  // namespace

TEST_CASE("a guarded call marks its component and method for its duration only") {
  Guarded<Probe> object(std::make_unique<Probe>(), PluginLink{"test.visualizer.marked", nullptr});
  CHECK(plugin_call_in_progress(nullptr) == nullptr);
  const std::string during = object.call("build", [](const Probe& p) { return p.running(); });
  CHECK(during == "plugin 'test.visualizer.marked' in build");
  CHECK(plugin_call_in_progress(nullptr) == nullptr);

  // An exception leaves no mark behind.
  CHECK_THROWS(object.call("build", [](const Probe&) -> int { throw std::runtime_error("no"); }));
  CHECK(plugin_call_in_progress(nullptr) == nullptr);
}

TEST_CASE("a nested guarded call restores the outer mark") {
  Guarded<Probe> outer(std::make_unique<Probe>(), PluginLink{"test.solver.outer", nullptr});
  Guarded<Probe> inner(std::make_unique<Probe>(),
                       PluginLink{"test.failure_criterion.inner", nullptr});
  const std::string after_inner = outer.call("solve", [&](const Probe& p) {
    CHECK(inner.call("failure_margin", [](const Probe& q) { return q.running(); }) ==
          "plugin 'test.failure_criterion.inner' in failure_margin");
    return p.running();
  });
  CHECK(after_inner == "plugin 'test.solver.outer' in solve");
}

TEST_CASE("a call in progress on another thread is found") {
  Guarded<Probe> object(std::make_unique<Probe>(), PluginLink{"test.interpolator.busy", nullptr});
  std::atomic<bool> inside{false}, release{false};
  std::thread worker([&] {
    object.call("fit", [&](const Probe&) {
      inside = true;
      while (!release) std::this_thread::yield();
      return 0;
    });
  });
  while (!inside) std::this_thread::yield();
  const char* method = nullptr;
  const PluginLink* link = plugin_call_in_progress(&method);
  REQUIRE(link);
  CHECK(link->component_id == "test.interpolator.busy");
  CHECK(std::string(method) == "fit");
  release = true;
  worker.join();
  CHECK(plugin_call_in_progress(nullptr) == nullptr);
}

TEST_CASE("handler text is formatted without allocation and truncated safely") {
  char buffer[12];
  std::size_t used = 0;
  append_text(buffer, sizeof buffer, &used, "signal ");
  append_number(buffer, sizeof buffer, &used, -11);
  CHECK(std::string(buffer) == "signal -11");
  append_text(buffer, sizeof buffer, &used, " and more");
  CHECK(std::string(buffer) == "signal -11 ");
  CHECK(used == sizeof buffer - 1);
}

TEST_CASE("threads that ended give their slot back, so later threads are still named") {
  // More threads than there are slots (256), one after another, as the
  // desktop program starts one per job and per layer build.
  Guarded<Probe> object(std::make_unique<Probe>(), PluginLink{"test.visualizer.many", nullptr});
  std::string last;
  for (int n = 0; n < 600; ++n) {
    std::thread job(
        [&] { last = object.call("build", [](const Probe& p) { return p.running(); }); });
    job.join();
    if (last != "plugin 'test.visualizer.many' in build") break;
  }
  CHECK(last == "plugin 'test.visualizer.many' in build");
}
