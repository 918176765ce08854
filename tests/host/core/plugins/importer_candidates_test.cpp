// Several importers list ".csv" (event catalogues; sensors, rays and grid
// points): with none named, each is tried in scan order until one accepts
// the file, and a refusal by all gives every importer's reason.
#include "core/plugins/importer_candidates.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace adit;
using adit::core::ComponentEntry;

namespace {

std::vector<ComponentEntry> entries(std::vector<std::string> ids) {
  std::vector<ComponentEntry> out;
  for (std::string& id : ids) {
    ComponentEntry entry;
    entry.id = std::move(id);
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

TEST_CASE("the first importer that accepts the file gives the answer", "[plugins][importers]") {
  std::vector<std::string> tried;
  const auto read = [&](const ComponentEntry& entry) {
    tried.push_back(entry.id);
    if (entry.id == "grid") throw Error("row 2 is off the regular lattice");
    return entry.id.size();
  };
  CHECK(core::read_with_first_accepting(entries({"grid", "catalogue", "other"}), "e.csv", read) ==
        9);
  CHECK(tried == std::vector<std::string>{"grid", "catalogue"});  // the third never runs
}

TEST_CASE("a refusal by every importer names each and its reason, a lone one passes unchanged",
          "[plugins][importers]") {
  const auto refuse = [](const ComponentEntry& entry) -> int {
    throw Error("not for " + entry.id);
  };
  CHECK_THROWS_WITH(
      core::read_with_first_accepting(entries({"a", "b"}), "odd.csv", refuse),
      "odd.csv: none of the 2 importers that read its extension accepts it:\n  a: not for a\n"
      "  b: not for b");
  CHECK_THROWS_WITH(core::read_with_first_accepting(entries({"a"}), "odd.csv", refuse),
                    "not for a");
}

TEST_CASE("Ctrl+C and a memory refusal end the tries at once", "[plugins][importers]") {
  int calls = 0;
  const auto cancelled = [&](const ComponentEntry&) -> int {
    ++calls;
    throw Cancelled();
  };
  CHECK_THROWS_AS(core::read_with_first_accepting(entries({"a", "b"}), "e.csv", cancelled),
                  Cancelled);
  CHECK(calls == 1);
  const auto too_big = [&](const ComponentEntry&) -> int { throw NotEnoughMemory("needs 90 GB"); };
  CHECK_THROWS_AS(core::read_with_first_accepting(entries({"a", "b"}), "e.csv", too_big),
                  NotEnoughMemory);
}

TEST_CASE("the bundled importers of .csv are all candidates, in scan order, unless one is named",
          "[plugins][importers]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  std::vector<std::string> ids;
  for (const ComponentEntry& entry : core::importer_candidates(registry, "", "/data/EVENTS.CSV"))
    ids.push_back(entry.id);
  CHECK(ids == std::vector<std::string>{"adit.importer.array_csv", "adit.importer.catalogue_csv"});

  const std::vector<ComponentEntry> named =
      core::importer_candidates(registry, "adit.importer.catalogue_csv", "a.txt");
  REQUIRE(named.size() == 1);
  CHECK(named[0].id == "adit.importer.catalogue_csv");
  CHECK_THROWS_WITH(core::importer_candidates(registry, "adit.importer.none", "a.csv"),
                    Catch::Contains("adit.importer.none"));
  CHECK_THROWS_WITH(core::importer_candidates(registry, "", "a.unknown_extension"),
                    Catch::Contains(".unknown_extension"));
}
