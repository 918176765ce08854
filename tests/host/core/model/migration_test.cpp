// Version 0 models (the pre-release layout) are migrated on load.
#include "core/model/model_file.h"

#include "temp_folder.h"

#include <catch2/catch.hpp>

using namespace adit::core;
using namespace adit::test;

TEST_CASE("a version 0 model migrates to version 1", "[migration]") {
  TempFolder folder;
  write_text(folder.file("cavern.obj"), "v 0 0 0\n");
  write_text(folder.file("old.adit"), R"({
    "format": "adit-model", "version": 0,
    "rock": {"youngs_modulus": 30000, "poisson_ratio": 0.3},
    "stress": {"xx": 12, "yy": 8, "zz": 20, "xy": 1, "yz": 0, "zx": -2},
    "openings": [{"name": "cavern", "mesh": "cavern.obj"}],
    "grid": {"origin": [0, 0, 0], "size": [10, 10, 10], "cells": [5, 5, 5]}
  })");
  std::vector<std::string> warnings;
  const Model m = load_model(folder.file("old.adit"), {}, &warnings);
  CHECK(m.material.E == 30000);
  CHECK(m.material.nu == 0.3);
  CHECK(m.field_stress.components == adit::StressTensor{12, 8, 20, 1, 0, -2});
  REQUIRE(m.excavations.size() == 1);
  CHECK(m.excavations[0].name == "cavern");
  CHECK(m.excavations[0].surface == folder.file("cavern.obj"));
  REQUIRE(m.grids.size() == 1);
  CHECK(m.grids[0].name == "grid");
  CHECK(m.grids[0].cells == std::array<int, 3>{5, 5, 5});
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("migrated from version 0") != std::string::npos);

  // Saved again, it is a version 1 file with the new keys that loads the same.
  save_model(m, folder.file("new.adit"));
  const ModelJson j = read_model_json(folder.file("new.adit"));
  CHECK(j["version"] == 1);
  CHECK(j.contains("material"));
  CHECK_FALSE(j.contains("rock"));
  CHECK(load_model(folder.file("new.adit")) == m);
}

TEST_CASE("migration keeps version-0 mistakes reportable", "[migration]") {
  ModelJson j = ModelJson::parse(R"({"format": "adit-model", "version": 0,
      "rock": {"youngs_modulus": -5, "poisson_ratio": 0.3}, "stress": {"xx": 1}})");
  ModelDiagnostics d;
  migrate_model_json(j, d);
  model_from_json(j, "", true, d);
  REQUIRE_FALSE(d.errors.empty());
  CHECK(d.errors[0] == "material.E: must be > 0 (MPa)");
}
