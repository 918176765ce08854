// The probe cache: a second scan starts no probe; a library whose file
// changed is probed again; a corrupt cache is ignored and rewritten.
#include "test_folders.h"

#include "core/plugins/plugin_registry.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using adit::core::LibraryEntry;
using adit::core::PluginRegistry;
using adit::core::ProbeCache;
using adit::core::ProbeSettings;
using adit::core::ProbeVerdict;
using namespace adit::test;

namespace {

ProbeSettings settings_for(const std::string& cache_file) {
  ProbeSettings settings = ProbeSettings::standard();
  settings.cache_file = cache_file;
  return settings;
}

std::string faulty(const std::string& file_name) {
  return std::string(ADIT_FAULTY_FIXTURE_DIR) + "/" + file_name;
}

}  // namespace

TEST_CASE("a second scan takes the probes' verdicts from the cache") {
  TemporaryFolder folder;
  const std::string cache = folder.file("cache/probes.json");  // its folder is created
  copy_file(fixture("good_plugin.so"), folder.file("good_plugin.so"));
  copy_file(faulty("crashing_id_plugin.so"), folder.file("crashing_id_plugin.so"));

  PluginRegistry first({folder.path()}, settings_for(cache));
  first.rescan();
  CHECK(first.probes_started() == 2);
  REQUIRE(exists(cache));
  const auto written = std::filesystem::last_write_time(cache);

  PluginRegistry second({folder.path()}, settings_for(cache));
  second.rescan();
  CHECK(second.probes_started() == 0);
  CHECK(std::filesystem::last_write_time(cache) == written);  // nothing new to write
  REQUIRE(second.libraries().size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(second.libraries()[i].loaded == first.libraries()[i].loaded);
    CHECK(second.libraries()[i].reason == first.libraries()[i].reason);
  }
  CHECK(second.libraries()[0].reason == "crashed in the probe: signal 11 (Segmentation fault)");
  CHECK(second.libraries()[1].loaded);
}

TEST_CASE("a library file that changed is probed again") {
  TemporaryFolder folder;
  const std::string cache = folder.file("probes.json");
  const std::string library = folder.file("changing_plugin.so");
  copy_file(faulty("crashing_id_plugin.so"), library);
  {
    PluginRegistry registry({folder.path()}, settings_for(cache));
    registry.rescan();
    CHECK(registry.probes_started() == 1);
    CHECK_FALSE(registry.libraries().at(0).loaded);
  }
  // Fixed: the good plugin under the same name (another size and time).
  copy_file(fixture("good_plugin.so"), library);
  std::filesystem::last_write_time(
      library, std::filesystem::last_write_time(library) + std::chrono::seconds(5));
  PluginRegistry registry({folder.path()}, settings_for(cache));
  registry.rescan();
  CHECK(registry.probes_started() == 1);
  CHECK(registry.libraries().at(0).loaded);
  CHECK(registry.libraries().at(0).reason.empty());
}

TEST_CASE("a corrupt probe cache is ignored and rewritten") {
  TemporaryFolder folder;
  const std::string cache = folder.file("probes.json");
  copy_file(fixture("good_plugin.so"), folder.file("good_plugin.so"));
  for (const char* garbage : {"{not json", "", "{\"format\": 7}", "[1, 2, 3]"}) {
    INFO("cache held: " << garbage);
    write_text(cache, garbage);
    PluginRegistry registry({folder.path()}, settings_for(cache));
    registry.rescan();
    CHECK(registry.probes_started() == 1);
    CHECK(registry.libraries().at(0).loaded);
    std::ifstream in(cache);
    const nlohmann::json rewritten = nlohmann::json::parse(in);
    CHECK(rewritten["libraries"][folder.file("good_plugin.so")]["accepted"] == true);
  }
}

TEST_CASE(
    "the cache keeps each verdict with the file's size and time, and drops files that are gone") {
  TemporaryFolder folder;
  const std::string cache = folder.file("probes.json");
  const std::string kept = folder.file("kept.so"), gone = folder.file("gone.so");
  write_text(kept, "kept");
  write_text(gone, "gone");
  {
    ProbeCache probes(cache);
    probes.store(kept, ProbeVerdict{false, "crashed in the probe: signal 6 (Aborted)"});
    probes.store(gone, ProbeVerdict{true, ""});
    probes.save();
  }
  std::filesystem::remove(gone);
  {
    ProbeCache probes(cache);
    REQUIRE(probes.find(kept));
    CHECK(probes.find(kept)->reason == "crashed in the probe: signal 6 (Aborted)");
    CHECK_FALSE(probes.find(gone));
    probes.store(kept, ProbeVerdict{false, "again"});
    probes.save();
  }
  std::ifstream in(cache);
  const nlohmann::json written = nlohmann::json::parse(in);
  CHECK(written["libraries"].size() == 1);
  CHECK(written["libraries"][kept]["size"] == 4);
  write_text(kept, "changed");
  CHECK_FALSE(ProbeCache(cache).find(kept));
}

TEST_CASE("the standard cache file follows XDG_CACHE_HOME, else HOME") {
  const char* saved_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string xdg = saved_xdg ? saved_xdg : "";
  ::setenv("XDG_CACHE_HOME", "/somewhere/cache", 1);
  CHECK(ProbeCache::standard_file() == "/somewhere/cache/adit/plugin-probes.json");
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // ignored, as the XDG spec says
  const char* home = std::getenv("HOME");
  if (home)
    CHECK(ProbeCache::standard_file() == std::string(home) + "/.cache/adit/plugin-probes.json");
  if (saved_xdg)
    ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  else
    ::unsetenv("XDG_CACHE_HOME");
}
