// Scanning a folder of deliberately faulty plugins: a library that crashes
// or hangs while loading is refused with the reason found in the probe
// process and never mapped into this one; one that throws is refused with
// its message; the good ones load and work beside them.
#include "test_folders.h"

#include "core/plugins/plugin_registry.h"

#include <adit/failure_criterion.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

using adit::core::LibraryEntry;
using adit::core::PluginRegistry;
using adit::core::ProbeSettings;
using namespace adit::test;

namespace {

const LibraryEntry& library(const PluginRegistry& registry, const std::string& file_name) {
  for (const LibraryEntry& e : registry.libraries())
    if (std::filesystem::path(e.path).filename() == file_name) return e;
  FAIL("no entry for " << file_name);
  throw std::logic_error("unreachable");
}

std::string faulty(const std::string& file_name) {
  return std::string(ADIT_FAULTY_FIXTURE_DIR) + "/" + file_name;
}

// The standard probe with a cache of the test's own.
ProbeSettings probe_with_cache(const TemporaryFolder& folder) {
  ProbeSettings settings = ProbeSettings::standard();
  settings.cache_file = folder.file("probes.json");
  return settings;
}

}  // namespace

TEST_CASE("a library that crashes while loading is refused with the signal and never loaded here") {
  TemporaryFolder cache;
  PluginRegistry registry({ADIT_FAULTY_FIXTURE_DIR, ADIT_FIXTURE_PLUGIN_DIR},
                          probe_with_cache(cache));
  registry.rescan();  // survives: the crashes happen in the probe

  for (const char* file : {"crashing_id_plugin.so", "crashing_register_plugin.so"}) {
    INFO(file);
    const LibraryEntry& crashing = library(registry, file);
    CHECK_FALSE(crashing.loaded);
    CHECK(crashing.reason == "crashed in the probe: signal 11 (Segmentation fault)");
    CHECK(crashing.id.rfind("test.crashing_", 0) == 0);  // the handshake is still shown
    CHECK_FALSE(is_mapped(faulty(file)));
  }
  const LibraryEntry& throwing = library(registry, "throwing_id_plugin.so");
  CHECK_FALSE(throwing.loaded);
  CHECK(throwing.reason == "creating importer #1 failed: id failed on purpose");
  CHECK_FALSE(is_mapped(faulty("throwing_id_plugin.so")));

  // The good libraries beside them load and work.
  CHECK(library(registry, "good_plugin.so").loaded);
  const LibraryEntry& runtime = library(registry, "faulty_runtime_plugin.so");
  CHECK(runtime.loaded);
  CHECK(runtime.component_ids == std::vector<std::string>{"test.failure_criterion.crashing",
                                                          "test.failure_criterion.hanging",
                                                          "test.visualizer.crashing",
                                                          "test.visualizer.hanging",
                                                          "test.visualizer.throwing"});
  CHECK(registry.create<adit::FailureCriterion>("test.failure_criterion.crashing")->name() ==
        "Crashing criterion fixture");
  // Probed: what the handshake accepted, and only that.
  std::size_t past_handshake = 0;
  for (const LibraryEntry& e : registry.libraries())
    if (e.loaded || e.reason.find("probe") != std::string::npos ||
        e.reason.find("failed") != std::string::npos ||
        e.reason.find("threw") != std::string::npos ||
        e.reason.find("already provided") != std::string::npos)
      ++past_handshake;
  CHECK(past_handshake >= 8);
  CHECK(registry.probes_started() == past_handshake);
}

TEST_CASE("a library that hangs while loading is refused after the probe's timeout") {
  TemporaryFolder cache;
  ProbeSettings settings = probe_with_cache(cache);
  settings.timeout = std::chrono::milliseconds(500);
  PluginRegistry registry({ADIT_HANGING_FIXTURE_DIR}, settings);
  const auto start = std::chrono::steady_clock::now();
  registry.rescan();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LibraryEntry& hanging = library(registry, "hanging_register_plugin.so");
  CHECK_FALSE(hanging.loaded);
  CHECK(hanging.reason == "did not finish in the probe within 0.5 s (hangs while loading)");
  CHECK(seconds < 2.0);
}

TEST_CASE(
    "a probe program that is missing refuses the library, naming the program, and is not cached") {
  TemporaryFolder cache;
  ProbeSettings settings = probe_with_cache(cache);
  settings.program = cache.file("no-such-probe");
  PluginRegistry registry({}, settings);
  const LibraryEntry entry = registry.load_file(fixture("good_plugin.so"));
  CHECK_FALSE(entry.loaded);
  CHECK(entry.reason.find("cannot start the plugin probe " + settings.program) == 0);
  CHECK_FALSE(exists(settings.cache_file));
}
