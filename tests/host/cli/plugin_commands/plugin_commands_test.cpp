// `adit plugins`, `adit conformance` and `adit import` end to end: output,
// the stable JSON shape and exit codes (0 ok, 1 invalid input, 2 usage or
// unreadable input).
#include "run_adit.h"

#include <adit/version.h>

#include <catch2/catch.hpp>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <regex>

using adit::test::run_adit;
using nlohmann::json;

namespace {

const json* library_named(const json& listing, const std::string& file_name) {
  for (const json& library : listing["libraries"]) {
    const std::string path = library["path"];
    if (path.size() >= file_name.size() && path.compare(path.size() - file_name.size(), file_name.size(), file_name) == 0)
      return &library;
  }
  return nullptr;
}

struct TempFile {
  std::string path;
  // The pid keeps two runs of the suite at once (two build trees) apart.
  TempFile(const std::string& name, const std::string& contents)
      : path("/tmp/adit-cli-test-" + std::to_string(getpid()) + "-" + name) {
    std::ofstream(path, std::ios::binary) << contents;
  }
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

TEST_CASE("adit plugins --json lists loaded and refused libraries in the documented shape") {
  auto run = run_adit("plugins --json", ADIT_FIXTURE_PLUGIN_DIR);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json listing = json::parse(run.out);
  const json* good = library_named(listing, "/good_plugin.so");
  REQUIRE(good);
  CHECK((*good)["loaded"] == true);
  CHECK((*good)["reason"] == "");
  CHECK((*good)["id"] == "test.good");
  CHECK((*good)["name"] == "Good fixture");
  CHECK((*good)["version"] == "1.2.3");
  CHECK((*good)["kinds"] == json::array({"importer"}));
  CHECK((*good)["sdk_version"] == ADIT_SDK_VERSION_STRING);
  CHECK((*good)["components"] == json::array({"test.good.reader"}));

  const json* not_plugin = library_named(listing, "/not_a_plugin.so");
  REQUIRE(not_plugin);
  CHECK((*not_plugin)["loaded"] == false);
  CHECK((*not_plugin)["reason"] == "not an Adit plugin (no .adit_plugin section)");
  const json* other_sdk = library_named(listing, "/other_sdk_plugin.so");
  REQUIRE(other_sdk);
  CHECK((*other_sdk)["reason"] == "built for SDK 99.0, host has " ADIT_SDK_VERSION_STRING);

  const json* reader = nullptr;
  for (const json& c : listing["components"])
    if (c["id"] == "test.good.reader") reader = &c;
  REQUIRE(reader);
  CHECK((*reader)["kind"] == "importer");
  CHECK((*reader)["name"] == "Good fixture reader");
  CHECK((*reader)["plugin"] == "test.good");
  REQUIRE((*reader)["parameters"].size() == 2);
  const json& scale = (*reader)["parameters"][0];
  for (const char* key : {"name", "type", "default", "min", "max", "unit", "help", "choices"}) CHECK(scale.contains(key));
  CHECK(scale["type"] == "real");
  CHECK(scale["default"] == 1.0);
}

TEST_CASE("adit plugins prints each library with its verdict") {
  auto run = run_adit("plugins", ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("not an Adit plugin (no .adit_plugin section)"));
  CHECK_THAT(run.out, Catch::Contains("importer test.good.reader: Good fixture reader [test.good]"));
  CHECK_THAT(run.out, Catch::Contains("scale (real, default 1, range [1e-06, 1e+06]): Multiplies every coordinate."));
  CHECK(run_adit("plugins extra").exit_code == 2);
  CHECK(run_adit("plugins --bogus").exit_code == 2);
  auto help = run_adit("plugins --help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::StartsWith("usage: adit plugins"));
}

TEST_CASE("adit conformance passes the good fixture and ends with the tally") {
  auto run = run_adit(std::string("conformance ") + GOOD_PLUGIN);
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  CHECK(std::regex_match(run.last_line(), std::regex("[1-9][0-9]* passed, 0 failed")));
}

TEST_CASE("adit conformance fails the faulty fixture with exit code 1") {
  auto run = run_adit(std::string("conformance ") + FAULTY_PLUGIN);
  INFO(run.out << run.err);
  CHECK(run.exit_code == 1);
  CHECK(std::regex_match(run.last_line(), std::regex("[0-9]+ passed, [1-9][0-9]* failed")));
  CHECK_THAT(run.out, Catch::Contains("FAIL  [test.faulty.reader] importer .obj: an empty file gives adit::Error naming it"));

  auto as_json = run_adit(std::string("conformance --json ") + FAULTY_PLUGIN);
  CHECK(as_json.exit_code == 1);
  const json report = json::parse(as_json.out);
  CHECK(report["failed"].get<int>() > 0);
  CHECK(report["library"]["id"] == "test.faulty");
  CHECK(report["checks"].size() == static_cast<std::size_t>(report["passed"].get<int>() + report["failed"].get<int>()));
}

TEST_CASE("adit conformance on a refused library, a missing file or without arguments") {
  auto refused = run_adit(std::string("conformance ") + ADIT_FIXTURE_PLUGIN_DIR + "/not_a_plugin.so");
  CHECK(refused.exit_code == 1);
  CHECK(refused.last_line() == "0 passed, 1 failed");
  CHECK_THAT(refused.out, Catch::Contains("refused: not an Adit plugin (no .adit_plugin section)"));
  auto missing = run_adit("conformance /no/such/plugin.so");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("cannot read /no/such/plugin.so"));
  CHECK(run_adit("conformance").exit_code == 2);
  CHECK(run_adit("conformance --help").exit_code == 0);
}

TEST_CASE("adit import reads a file with the chosen importer and counts what it read") {
  TempFile obj("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n");
  auto run = run_adit("import --json --plugin test.good.reader --param scale=2 " + obj.path, ADIT_FIXTURE_PLUGIN_DIR);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json summary = json::parse(run.out);
  CHECK(summary["importer"] == "test.good.reader");
  CHECK(summary["totals"]["surfaces"] == 1);
  CHECK(summary["totals"]["surface_vertices"] == 4);
  CHECK(summary["totals"]["triangles"] == 2);
  CHECK(summary["layers"][0]["layer"] == "0");

  auto text = run_adit("import --plugin test.good.reader " + obj.path, ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("layer \"0\": 1 surface (4 vertices, 2 triangles)"));
}

TEST_CASE("adit import reports bad files, parameters and importers with exit code 2") {
  TempFile bad("bad.obj", "v 0 0 0\nf 1 2 3\n");
  auto unreadable = run_adit("import --plugin test.good.reader " + bad.path, ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(unreadable.exit_code == 2);
  CHECK_THAT(unreadable.err, Catch::Contains(bad.path + ":2: face uses vertex 2 of 1"));

  auto bad_param = run_adit("import --plugin test.good.reader --param scale=big " + bad.path, ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(bad_param.exit_code == 2);
  CHECK_THAT(bad_param.err, Catch::Contains("parameter 'scale': 'big' is not a number"));

  auto unknown = run_adit("import --plugin nope " + bad.path, ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("no importer 'nope'; available: "));
  CHECK_THAT(unknown.err, Catch::Contains("test.good.reader"));

  TempFile odd("file.nothing-reads-this", "x");
  auto no_importer = run_adit("import " + odd.path, ADIT_FIXTURE_PLUGIN_DIR);
  CHECK(no_importer.exit_code == 2);
  CHECK_THAT(no_importer.err, Catch::Contains("no importer reads '.nothing-reads-this' files"));

  CHECK(run_adit("import /no/such/file.obj").exit_code == 2);
  CHECK(run_adit("import").exit_code == 2);
  CHECK(run_adit("import --help").exit_code == 0);
}

TEST_CASE("adit import exits with 1 when the importer returns invalid data") {
  TempFile words("words.obj", "not the sample\n");
  auto run = run_adit("import --plugin test.faulty.reader " + words.path, ADIT_CONFORMANCE_FIXTURE_DIR);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.err, Catch::Contains("the importer returned invalid data: surface '' (#0): triangle 0 uses vertex 99 of 3"));
}
