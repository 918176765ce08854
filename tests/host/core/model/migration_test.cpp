// Version 0 models (the pre-release layout) and the ids from before the id
// scheme of docs/plugins.md are migrated on load.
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
  CHECK(d.errors[0] == "material.E: must be in (0, 1e7] MPa");
}

TEST_CASE("ids from before the id scheme are replaced, each with a warning", "[migration]") {
  ModelJson j = ModelJson::parse(R"({"format": "adit-model", "version": 1,
      "material": {"E": 1, "nu": 0.2, "criterion": {"plugin": "mohr-coulomb"}},
      "materials": [{"name": "soft", "criterion": {"plugin": "adit.hoek-brown"}}],
      "excavations": [{"name": "a", "surface": "a.obj", "importer": "surface-importer"},
                      {"name": "b", "recipe": [{"plugin": "adit.extrusion"}, {"plugin": "adit.quadtree-facer"},
                                               {"plugin": "adit.skin"}, {"plugin": "acme.mesher.own"}]}],
      "datasets": [{"name": "d", "file": "d.dxf", "importer": "dxf-importer"}],
      "visuals": [{"plugin": "wall-contours"}, {"plugin": "isosurface"}, {"plugin": "stress-ribbons"}],
      "analysis": {"solver": "bem-solver"},
      "plugins": {"solver": "adit.bem", "visualizer": "cutting-plane"}})");
  ModelDiagnostics d;
  migrate_model_json(j, d);
  CHECK(j["material"]["criterion"]["plugin"] == "adit.failure_criterion.mohr_coulomb");
  CHECK(j["materials"][0]["criterion"]["plugin"] == "adit.hoek_brown");
  CHECK(j["excavations"][0]["importer"] == "adit.importer.surface");
  CHECK(j["excavations"][1]["recipe"][0]["plugin"] == "adit.mesher.extrusion");
  CHECK(j["excavations"][1]["recipe"][1]["plugin"] == "adit.mesher.quadtree_facer");
  CHECK(j["excavations"][1]["recipe"][2]["plugin"] == "adit.mesher.skin");
  CHECK(j["excavations"][1]["recipe"][3]["plugin"] == "acme.mesher.own");  // not a bundled id: kept
  CHECK(j["datasets"][0]["importer"] == "adit.importer.dxf");
  CHECK(j["visuals"][0]["plugin"] == "adit.visualizer.wall_contours");
  CHECK(j["visuals"][1]["plugin"] == "adit.visualizer.isosurface");
  CHECK(j["visuals"][2]["plugin"] == "adit.visualizer.stress_ribbons");
  CHECK(j["analysis"]["solver"] == "adit.solver.bem");
  CHECK(j["plugins"]["solver"] == "adit.bem_solver");
  CHECK(j["plugins"]["visualizer"] == "adit.visualizer.cutting_plane");
  CHECK(j["version"] == 1);
  CHECK(d.errors.empty());
  REQUIRE(d.warnings.size() == 13);
  CHECK(d.warnings[0] ==
        "material.criterion.plugin: 'mohr-coulomb' is now called 'adit.failure_criterion.mohr_coulomb'; "
        "saving writes the new id");
  CHECK(d.warnings[3] == "excavations[1].recipe[0].plugin: 'adit.extrusion' is now called 'adit.mesher.extrusion'; "
                         "saving writes the new id");

  // Current ids pass untouched and silently.
  ModelDiagnostics again;
  migrate_model_json(j, again);
  CHECK(again.warnings.empty());
}

TEST_CASE("a model naming an old criterion id loads, warns and saves the new id", "[migration]") {
  TempFolder folder;
  write_text(folder.file("cavern.obj"), "v 0 0 0\n");
  write_text(folder.file("old_ids.adit"), R"({
    "format": "adit-model", "version": 1,
    "material": {"E": 30000, "nu": 0.3, "criterion": {"plugin": "mohr-coulomb", "parameters": {"cohesion": 4}}},
    "field_stress": {"sxx": 10, "syy": 10, "szz": 10, "sxy": 0, "syz": 0, "szx": 0},
    "excavations": [{"name": "cavern", "surface": "cavern.obj"}],
    "analysis": {"solver": "bem-solver"}
  })");
  std::vector<std::string> warnings;
  const Model m = load_model(folder.file("old_ids.adit"), {}, &warnings);
  REQUIRE(m.material.criterion);
  CHECK(m.material.criterion->plugin == "adit.failure_criterion.mohr_coulomb");
  CHECK(m.analysis.solver == "adit.solver.bem");
  CHECK(warnings.size() == 2);
  save_model(m, folder.file("new_ids.adit"));
  const ModelJson j = read_model_json(folder.file("new_ids.adit"));
  CHECK(j["material"]["criterion"]["plugin"] == "adit.failure_criterion.mohr_coulomb");
  std::vector<std::string> none;
  load_model(folder.file("new_ids.adit"), {}, &none);
  CHECK(none.empty());
}
