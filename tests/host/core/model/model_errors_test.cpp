// Every error names its key path; unreadable files are told apart.
#include "core/model/model_file.h"

#include "temp_folder.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

using namespace adit::core;
using namespace adit::test;

namespace {

const char* kHeader = R"("format": "adit-model", "version": 1,)";

// The errors of a model body (without format/version), loaded from a folder
// holding a.obj.
std::vector<std::string> errors_of(const std::string& body, std::vector<std::string>* warnings = nullptr) {
  TempFolder folder;
  write_text(folder.file("a.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), std::string("{") + kHeader + body + "}");
  try {
    load_model(folder.file("m.adit"), {}, warnings);
  } catch (const InvalidModel& e) {
    return e.errors();
  }
  return {};
}

const std::string kGood = R"(
  "material": {"E": 50000, "nu": 0.25},
  "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
  "excavations": [{"name": "a", "surface": "a.obj"}])";

// kGood with `from` replaced by `to` (must occur).
std::string good_with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// What loading the file at path says: the UnreadableModel message,
// "invalid" for an InvalidModel, "other: ..." for any other exception, or
// "loaded".
std::string load_message(const std::string& path) {
  try {
    load_model(path);
  } catch (const UnreadableModel& e) {
    return e.what();
  } catch (const InvalidModel&) {
    return "invalid";
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
  return "loaded";
}

}  // namespace

TEST_CASE("the good model has no errors", "[model_errors]") {
  std::vector<std::string> warnings;
  CHECK(errors_of(kGood, &warnings).empty());
  CHECK(warnings.empty());
}

TEST_CASE("errors name the key path", "[model_errors]") {
  using Case = std::pair<std::string, std::string>;  // body, expected first error
  const std::vector<Case> cases = {
      {good_with("\"nu\": 0.25", "\"nu\": 0.5"), "material.nu: must be in [0, 0.5)"},
      {good_with("\"E\": 50000", "\"E\": -1"), "material.E: must be in (0, 1e7] MPa"},
      {good_with("\"E\": 50000", "\"E\": \"soft\""), "material.E: must be a number"},
      {good_with("\"E\": 50000, ", ""), "material.E: missing"},
      {good_with("a.obj\"}]", "a.obj\"}, {\"name\": \"b\", \"surface\": \"stope.obj\"}]"),
       "excavations[1].surface: file not found: stope.obj"},
      {good_with("\"name\": \"a\", ", ""), "excavations[0].name: missing"},
      {good_with("\"surface\": \"a.obj\"", "\"surface\": \"/dev/zero\""),
       "excavations[0].surface: is a device, not a file: /dev/zero"},
      {good_with("\"surface\": \"a.obj\"", "\"surface\": \"a.obj\", \"recipe\": []"),
       "excavations[0]: give either \"surface\" (a file) or \"recipe\""},
      {good_with("\"surface\": \"a.obj\"",
                 "\"recipe\": [{\"plugin\": \"adit.extrude\", \"inputs\": [\"nope\"]}]"),
       "excavations[0].recipe[0].inputs[0]: no polyline set named 'nope'"},
      {good_with("\"surface\": \"a.obj\"",
                 "\"recipe\": [{\"plugin\": \"adit.extrude\", \"inputs\": [{\"points\": [[0,0,0]]}]}]"),
       "excavations[0].recipe[0].inputs[0].points: a open polyline needs at least 2 points"},
      {good_with("\"szz\": 10", "\"szz\": 10, \"sigma1\": {}"),
       "field_stress: give either sxx..szx or sigma1, sigma2, sigma3, not both"},
      {good_with("{\"sxx\": 10, \"syy\": 10, \"szz\": 10}",
                 "{\"sigma1\": {\"magnitude\": 10, \"trend\": 0, \"plunge\": 0}, "
                 "\"sigma2\": {\"magnitude\": 20, \"trend\": 90, \"plunge\": 0}, "
                 "\"sigma3\": {\"magnitude\": 5, \"trend\": 0, \"plunge\": 90}}"),
       "field_stress.sigma2.magnitude: must not exceed sigma1.magnitude"},
      {good_with("{\"sxx\": 10, \"syy\": 10, \"szz\": 10}",
                 "{\"sigma1\": {\"magnitude\": 30, \"trend\": 0, \"plunge\": 0}, "
                 "\"sigma2\": {\"magnitude\": 20, \"trend\": 45, \"plunge\": 0}, "
                 "\"sigma3\": {\"magnitude\": 5, \"trend\": 0, \"plunge\": 90}}"),
       "field_stress.sigma2: direction is not perpendicular to sigma1 (within 2 degrees)"},
      {good_with("\"szz\": 10", "\"szz\": 10, \"gravity\": {\"unit_weight\": 0.027, \"k\": [1]}"),
       "field_stress.gravity.k: must be two horizontal-to-vertical ratios [k1, k2], each in [0, 100]"},
      {std::string("\"axes\": {\"z\": \"sideways\"},") + kGood,
       "axes.z: must be one of east, north, up, west, south, down (got \"sideways\")"},
      {std::string("\"axes\": {\"x\": \"north\"},") + kGood,
       "axes: x, y and z must each lie along a different one of east-west, north-south, up-down"},
      {std::string("\"units\": {\"length\": \"ft\"},") + kGood, "units.length: must be \"m\" (got \"ft\")"},
      {kGood + R"(, "grids": [{"name": "g", "origin": [0, 0], "size": [1, 1, 1], "cells": [2, 2, 2]}])",
       "grids[0].origin: must be a list of three numbers [x, y, z]"},
      {kGood + R"(, "grids": [{"name": "g", "origin": [0, 0, 0], "size": [1, 0, 1], "cells": [2, 2, 2]}])",
       "grids[0].cells: along y: size 0 goes with 0 cells (a flat grid), a size > 0 with 1 or more cells"},
      {kGood + R"(, "datasets": [{"name": "ev", "file": "events.csv"}])",
       "datasets[0].file: file not found: events.csv"},
      {kGood + R"(, "analysis": {"strength_factor": "ratio"})",
       "analysis.strength_factor: must be \"stress_ratio\" or \"shear_ratio\" (got \"ratio\")"},
      {kGood + R"(, "plugins": {"renderer": "x"})",
       "plugins.renderer: unknown interface (importer, mesher, solver, interpolator, visualizer, "
       "failure-criterion)"},
      {kGood + R"(, "visuals": [{"plugin": "v", "parameters": {"levels": [1, 2]}}])",
       "visuals[0].parameters.levels: must be a number, true/false or a string"},
      {good_with("\"nu\": 0.25", "\"nu\": 0.25, \"criterion\": {\"parameters\": {}}"),
       "material.criterion.plugin: missing"},
      {kGood + R"(, "polyline_sets": [{"name": "p", "polylines": []}, {"name": "p", "polylines": []}])",
       "polyline_sets[1].name: 'p' is used twice"},
      {good_with(R"("field_stress": {"sxx": 10, "syy": 10, "szz": 10},)", ""), "field_stress: missing"},
      // Finite but absurd numbers overflow later (1e308 squared is inf):
      // each is refused where it is read, with its documented range.
      {good_with("\"sxx\": 10", "\"sxx\": 1e308"), "field_stress.sxx: must be within +-1e9 (no model number is larger)"},
      {good_with("\"sxx\": 10", "\"sxx\": 2e4"), "field_stress.sxx: must be in [-10000, 10000] MPa"},
      {good_with("\"E\": 50000", "\"E\": 1e8"), "material.E: must be in (0, 1e7] MPa"},
      {good_with("\"szz\": 10", "\"szz\": 10, \"gravity\": {\"gradient\": {\"szz\": 5}}"),
       "field_stress.gravity.gradient.szz: must be in [-1, 1] MPa per m"},
      {good_with("\"szz\": 10", "\"szz\": 10, \"gravity\": {\"unit_weight\": 27}"),
       "field_stress.gravity.unit_weight: must be in (0, 1] MPa per m (rock: about 0.027)"},
      {good_with("{\"sxx\": 10, \"syy\": 10, \"szz\": 10}",
                 "{\"sigma1\": {\"magnitude\": 1e5, \"trend\": 0, \"plunge\": 0}, "
                 "\"sigma2\": {\"magnitude\": 20, \"trend\": 90, \"plunge\": 0}, "
                 "\"sigma3\": {\"magnitude\": 5, \"trend\": 0, \"plunge\": 90}}"),
       "field_stress.sigma1.magnitude: must be in [-10000, 10000] MPa"},
      {kGood + R"(, "grids": [{"name": "g", "origin": [0, 0, 1e300], "size": [1, 1, 1], "cells": [2, 2, 2]}])",
       "grids[0].origin: must be a list of three finite numbers [x, y, z], each within +-1e9"},
      {kGood + R"(, "polyline_sets": [{"name": "p", "polylines": [{"points": [[0, 0, 0], [1e12, 0, 0]]}]}])",
       "polyline_sets[0].polylines[0].points[1]: must be [x, y, z] with finite numbers, each within +-1e9"},
  };
  for (const auto& [body, expected] : cases) {
    INFO(body);
    const std::vector<std::string> errors = errors_of(body);
    REQUIRE_FALSE(errors.empty());
    CHECK(errors.front() == expected);
  }
}

TEST_CASE("all errors are reported, not only the first", "[model_errors]") {
  const auto errors = errors_of(R"(
    "material": {"E": 0, "nu": 0.7},
    "field_stress": {"sxx": "high"},
    "excavations": [{"name": "a", "surface": "missing.obj"}, {"name": "a", "surface": "a.obj"}])");
  const std::vector<std::string> expected = {
      "material.E: must be in (0, 1e7] MPa", "material.nu: must be in [0, 0.5)",
      "field_stress.sxx: must be a number", "excavations[0].surface: file not found: missing.obj",
      "excavations[1].name: 'a' is used twice"};
  CHECK(errors == expected);
}

TEST_CASE("unknown keys are warned about, with their path", "[model_errors]") {
  std::vector<std::string> warnings;
  const auto errors = errors_of(good_with("\"nu\": 0.25", "\"nu\": 0.25, \"density\": 2700") +
                                    ", \"colour\": \"red\"",
                                &warnings);
  CHECK(errors.empty());
  CHECK(warnings == std::vector<std::string>{"material.density: unknown key (ignored)",
                                             "colour: unknown key (ignored)"});
}

TEST_CASE("unreadable files are told apart from invalid ones", "[model_errors]") {
  TempFolder folder;
  auto message = [&](const std::string& text) {
    write_text(folder.file("m.adit"), text);
    return load_message(folder.file("m.adit"));
  };
  CHECK(message("{\"format\": \"adit-model\",\n \"version\": 1,,}").find("not valid JSON") !=
        std::string::npos);
  CHECK(message("{\"format\": \"adit-model\",\n \"version\": 1,,}").find("line 2") !=
        std::string::npos);
  CHECK(message("[1, 2]").find("not an Adit model") != std::string::npos);
  CHECK(message("{\"version\": 1}").find("\"format\": \"adit-model\" is missing") !=
        std::string::npos);
  CHECK(message("{\"format\": \"other\", \"version\": 1}").find("not an Adit model") !=
        std::string::npos);
  CHECK(message("{\"format\": \"adit-model\", \"version\": 2}")
            .find("version 2 is newer than this Adit reads (up to 1)") != std::string::npos);
  CHECK(message("{\"format\": \"adit-model\", \"version\": 1}") == "invalid");
  CHECK_THROWS_AS(load_model(folder.file("absent.adit")), UnreadableModel);
}

TEST_CASE("a number too large for a double names its key path", "[model_errors]") {
  TempFolder folder;
  auto message = [&](const std::string& text) {
    write_text(folder.file("m.adit"), text);
    return load_message(folder.file("m.adit"));
  };
  const std::string field = message(std::string("{") + kHeader + R"("field_stress": {"sxx": 1e999}})");
  INFO(field);
  CHECK(field.rfind(folder.file("m.adit") + ": field_stress.sxx: ", 0) == 0);
  CHECK(field.find("1e999") != std::string::npos);
  const std::string point =
      message(std::string("{") + kHeader + R"("polyline_sets": [{"polylines": [{"points": [[0, 1, 2], [3, 4, -1e999]]}]}]})");
  INFO(point);
  CHECK(point.find(": polyline_sets[0].polylines[0].points[1][2]: ") != std::string::npos);
}

TEST_CASE("what is not a regular file is called what it is", "[model_errors]") {
  TempFolder folder;
  auto message = load_message;
  CHECK(message(folder.file("")) == folder.file("") + ": is a directory, not a file");
  CHECK(message("/dev/zero") == "/dev/zero: is a device, not a file");
  CHECK(message(folder.file("absent.adit")) == folder.file("absent.adit") + ": file not found");
  const std::string fifo = folder.file("pipe.adit");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(message(fifo) == fifo + ": is a FIFO (named pipe), not a file");
}

TEST_CASE("a model file over 64 MiB is refused before it is read", "[model_errors]") {
  TempFolder folder;
  const std::string path = folder.file("huge.adit");
  {
    std::ofstream out(path, std::ios::binary);
    out << "{";
  }
  // A sparse file: 65 MiB long at no cost in disk or time.
  std::filesystem::resize_file(path, 65ull * 1024 * 1024);
  try {
    load_model(path);
    FAIL("loaded");
  } catch (const UnreadableModel& e) {
    CHECK(std::string(e.what()).find("65 MiB is more than a model file may hold (64 MiB)") !=
          std::string::npos);
  }
}
