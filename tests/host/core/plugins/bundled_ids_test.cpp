// Every bundled plugin loads and follows the id scheme of docs/plugins.md:
// plugin id adit.<its file name>, component ids adit.<kind>.<name>, all
// lower-case snake_case words.
#include "core/plugins/plugin_registry.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

using adit::core::PluginRegistry;

TEST_CASE("bundled plugins are named adit.<file> and their components adit.<kind>.<name>") {
  PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  REQUIRE(registry.libraries().size() >= 14);  // built with this test (add_dependencies)
  const std::regex word("[a-z0-9]+(_[a-z0-9]+)*");
  for (const adit::core::LibraryEntry& library : registry.libraries()) {
    INFO(library.path << ": " << library.reason);
    CHECK(library.loaded);
    const std::string stem = std::filesystem::path(library.path).stem().string();
    CHECK(std::regex_match(stem, word));
    CHECK(library.id == "adit." + stem);
  }
  for (const adit::core::ComponentEntry& component : registry.components()) {
    std::string kind = adit::kind_name(component.kind);
    for (char& c : kind) c = c == '-' ? '_' : c;
    const std::string prefix = "adit." + kind + ".";
    INFO(component.id << " from " << component.plugin_id);
    REQUIRE(component.id.rfind(prefix, 0) == 0);
    CHECK(std::regex_match(component.id.substr(prefix.size()), word));
    CHECK(component.id != component.plugin_id);
  }
}
