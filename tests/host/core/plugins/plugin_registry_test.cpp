// The registry against fixture plugins: each refused one with its reason
// and none of its code run, the good one loaded and usable, rescan picking
// up a library dropped in later, and objects keeping their library loaded.
#include "test_folders.h"

#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"

#include <adit/importer.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using adit::core::LibraryEntry;
using adit::core::PluginRegistry;
using namespace adit::test;

namespace {

const LibraryEntry& entry_named(const PluginRegistry& registry, const std::string& file_name) {
  for (const LibraryEntry& e : registry.libraries())
    if (std::filesystem::path(e.path).filename() == file_name) return e;
  FAIL("no entry for " << file_name);
  throw std::logic_error("unreachable");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Scans the fixture folder with static-initializer markers going to a
// fresh folder.
struct FixtureScan {
  TemporaryFolder markers;
  PluginRegistry registry{{ADIT_FIXTURE_PLUGIN_DIR}};
  FixtureScan() {
    ::setenv("ADIT_TEST_MARKER_DIR", markers.path().c_str(), 1);
    registry.rescan();
  }
  ~FixtureScan() { ::unsetenv("ADIT_TEST_MARKER_DIR"); }
};

}  // namespace

TEST_CASE("every fixture library is listed, loaded or refused with its reason") {
  FixtureScan scan;
  const PluginRegistry& r = scan.registry;
  CHECK(r.libraries().size() == 9);

  const LibraryEntry& good = entry_named(r, "good_plugin.so");
  CHECK(good.loaded);
  CHECK(good.reason.empty());
  CHECK(good.id == "test.good");
  CHECK(good.name == "Good fixture");
  CHECK(good.version == "1.2.3");
  CHECK(good.kinds == "importer");
  CHECK(good.sdk_version == ADIT_SDK_VERSION_STRING);
  CHECK(good.component_ids == std::vector<std::string>{"test.good.reader"});

  const LibraryEntry& other_sdk = entry_named(r, "other_sdk_plugin.so");
  CHECK_FALSE(other_sdk.loaded);
  CHECK(other_sdk.reason == "built for SDK 99.0, host has " ADIT_SDK_VERSION_STRING);
  CHECK(other_sdk.id == "test.other-sdk");  // metadata readable although refused

  const LibraryEntry& newer = entry_named(r, "newer_minor_plugin.so");
  CHECK_FALSE(newer.loaded);
  CHECK(contains(newer.reason, "newer than the host"));

  const LibraryEntry& layout = entry_named(r, "layout_plugin.so");
  CHECK_FALSE(layout.loaded);
  const auto host = adit::current_layout();
  CHECK(contains(layout.reason, "data layout differs (slot 3: plugin " + std::to_string(host.slot[3] + 8) +
                                    ", host " + std::to_string(host.slot[3])));

  const LibraryEntry& not_plugin = entry_named(r, "not_a_plugin.so");
  CHECK_FALSE(not_plugin.loaded);
  CHECK(not_plugin.reason == "not an Adit plugin (no .adit_plugin section)");
  CHECK(not_plugin.id.empty());

  const LibraryEntry& no_entry = entry_named(r, "no_entry_plugin.so");
  CHECK_FALSE(no_entry.loaded);
  CHECK(no_entry.reason == "no entry point adit_plugin_register");

  const LibraryEntry& throwing_register = entry_named(r, "throwing_register_plugin.so");
  CHECK_FALSE(throwing_register.loaded);
  CHECK(contains(throwing_register.reason, "adit_plugin_register threw: register failed on purpose"));

  const LibraryEntry& throwing_constructor = entry_named(r, "throwing_constructor_plugin.so");
  CHECK_FALSE(throwing_constructor.loaded);
  CHECK(contains(throwing_constructor.reason, "constructor failed on purpose"));

  const LibraryEntry& twin = entry_named(r, "twin_plugin.so");
  CHECK_FALSE(twin.loaded);
  CHECK(contains(twin.reason, "component id 'test.good.reader' is already provided by " + good.path));

  // Only the good library's component is offered.
  REQUIRE(r.components().size() == 1);
  CHECK(r.components()[0].plugin_id == "test.good");
}

TEST_CASE("no code of a library refused by the handshake ever runs") {
  FixtureScan scan;
  // Positive control: the marker mechanism works for a library that loads
  // (a private copy, in case this process loaded the fixture before).
  TemporaryFolder folder;
  copy_file(fixture("good_plugin.so"), folder.file("marker_control.so"));
  PluginRegistry control({folder.path()});
  control.rescan();
  CHECK(exists(scan.markers.file("good_plugin.ran")));
  for (const char* refused : {"other_sdk_plugin", "newer_minor_plugin", "layout_plugin", "not_a_plugin", "no_entry_plugin"}) {
    INFO(refused);
    CHECK_FALSE(exists(scan.markers.file(std::string(refused) + ".ran")));
  }
  CHECK_FALSE(exists(scan.markers.file("other_sdk_plugin.registered")));
}

TEST_CASE("the good plugin's component is described and usable") {
  FixtureScan scan;
  const PluginRegistry& r = scan.registry;
  const adit::core::ComponentEntry* entry = r.find("test.good.reader");
  REQUIRE(entry);
  CHECK(entry->kind == adit::Kind::Importer);
  CHECK(entry->name == "Good fixture reader");
  CHECK(entry->description == "Reads a subset of OBJ.");
  CHECK(entry->extensions == std::vector<std::string>{".obj"});
  REQUIRE(entry->parameters.size() == 2);
  CHECK(entry->parameters[0].name == "scale");
  CHECK(r.components(adit::Kind::Importer).size() == 1);
  CHECK(r.components(adit::Kind::Mesher).empty());
  CHECK(&r.importer_for_file("/some/where/Model.OBJ") == entry);  // extension case-insensitive

  TemporaryFolder folder;
  write_text(folder.file("t.obj"), "v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n");
  auto importer = r.create<adit::Importer>("test.good.reader");
  adit::ParamValues params;
  params.set("scale", 0.5);
  adit::SilentProgress progress;
  adit::ImportedData data = importer->read(folder.file("t.obj"), params, progress);
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].vertices[1].x == 1.0);  // 2 * 0.5, exact in binary
}

TEST_CASE("asking for a missing component names what is available") {
  FixtureScan scan;
  const PluginRegistry& r = scan.registry;
  try {
    r.create<adit::Importer>("nope");
    FAIL("no exception");
  } catch (const adit::Error& e) {
    CHECK(std::string(e.what()) == "no importer 'nope'; available: test.good.reader");
  }
  CHECK_THROWS_WITH(r.create<adit::Mesher>("test.good.reader"), "no mesher 'test.good.reader'; available: none");
  CHECK_THROWS_WITH(r.importer_for_file("a.xyz"),
                    "no importer reads '.xyz' files (a.xyz); importers read: .obj");
}

TEST_CASE("an error thrown by plugin code reaches the host as a host-made adit::Error") {
  FixtureScan scan;
  auto importer = scan.registry.create<adit::Importer>("test.good.reader");
  TemporaryFolder folder;
  write_text(folder.file("bad.obj"), "v 0 0 0\nf 1 2 3\n");
  adit::SilentProgress progress;
  adit::ParamValues params;
  params.set("scale", 1.0);
  CHECK_THROWS_WITH(adit::core::call_plugin("test.good.reader", [&] { return importer->read(folder.file("bad.obj"), params, progress); }),
                    Catch::Contains("bad.obj:2: face uses vertex 2 of 1"));
}

TEST_CASE("rescan picks up a library copied in after the first scan") {
  TemporaryFolder folder;
  PluginRegistry registry({folder.path()});
  registry.rescan();
  CHECK(registry.libraries().empty());
  CHECK(registry.components().empty());

  copy_file(fixture("good_plugin.so"), folder.file("dropped_in.so"));
  copy_file(fixture("not_a_plugin.so"), folder.file("also_dropped.so"));
  registry.rescan();
  REQUIRE(registry.libraries().size() == 2);
  CHECK(registry.find("test.good.reader"));

  // A second rescan keeps the loaded library once and re-examines the refused one.
  registry.rescan();
  CHECK(registry.libraries().size() == 2);
  CHECK(registry.components().size() == 1);
  CHECK_FALSE(entry_named(registry, "also_dropped.so").loaded);
}

TEST_CASE("the same file reached through two folders is listed once") {
  PluginRegistry registry({ADIT_FIXTURE_PLUGIN_DIR, std::string(ADIT_FIXTURE_PLUGIN_DIR) + "/."});
  registry.rescan();
  CHECK(registry.libraries().size() == 9);
}

TEST_CASE("a second copy of a loaded plugin is refused, not loaded twice") {
  TemporaryFolder first, second;
  copy_file(fixture("good_plugin.so"), first.file("good_plugin.so"));
  copy_file(fixture("good_plugin.so"), second.file("good_plugin.so"));
  PluginRegistry registry({first.path(), second.path()});
  registry.rescan();
  REQUIRE(registry.libraries().size() == 2);
  CHECK(registry.libraries()[0].loaded);
  CHECK(registry.libraries()[1].reason == "plugin 'test.good' is already loaded from " + registry.libraries()[0].path);
}

TEST_CASE("an object made by a plugin keeps its library loaded until it is destroyed") {
  TemporaryFolder folder;
  // A private copy, so no other test's registry holds this file mapped.
  const std::string path = folder.file("kept_alive.so");
  copy_file(fixture("good_plugin.so"), path);
  std::shared_ptr<adit::Importer> importer;
  {
    PluginRegistry registry({folder.path()});
    registry.rescan();
    REQUIRE(is_mapped(path));
    importer = registry.create<adit::Importer>("test.good.reader");
  }
  // The registry is gone; the object still works because its library stayed.
  CHECK(is_mapped(path));
  CHECK(importer->name() == "Good fixture reader");
  importer.reset();
  CHECK_FALSE(is_mapped(path));  // the last object gone, the library is unloaded
}

TEST_CASE("load_file examines exactly one library") {
  PluginRegistry registry;
  const LibraryEntry& refused = registry.load_file(fixture("layout_plugin.so"));
  CHECK_FALSE(refused.loaded);
  const LibraryEntry& loaded = registry.load_file(fixture("good_plugin.so"));
  CHECK(loaded.loaded);
  CHECK(registry.libraries().size() == 2);
  const LibraryEntry& missing = registry.load_file("/no/such/plugin.so");
  CHECK(missing.reason == "no such file");
}
