// A model with invalid values opens in the desktop program with its errors
// listed (as `adit validate` lists them) instead of an empty document, and
// the analysis waits until each is fixed or its shown value accepted.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/model_errors.h"

#include "core/document/commands.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

bool logged(const App& app, LogLevel level, const std::string& text) {
  for (const LogLine& line : app.log.lines())
    if (line.level == level && line.text.find(text) != std::string::npos) return true;
  return false;
}

// The sphere example with Poisson's ratio 0.7 and a negative Young's modulus.
fs::path write_invalid_sphere(const fs::path& folder) {
  const fs::path file = folder / "invalid sphere.adit";
  std::ofstream out(file);
  out << R"({"format": "adit-model", "version": 1,
  "material": {"E": -5.0, "nu": 0.7},
  "field_stress": {"sxx": 10.0, "syy": 10.0, "szz": 10.0, "sxy": 0.0, "syz": 0.0, "szx": 0.0},
  "excavations": [{"name": "sphere", "surface": ")"
      << ADIT_SOURCE_DIR << R"(/assets/examples/surfaces/sphere.obj"}],
  "grids": [{"name": "plan", "origin": [-3, -3, 0], "size": [6, 6, 0], "cells": [-4, 8, 0]}]})";
  return file;
}

}  // namespace

TEST_CASE("error_section takes the key path's first name", "[gui][model_errors]") {
  CHECK(error_section("material.nu: must be within [0, 0.5)") == "material");
  CHECK(error_section("excavations[2].parts[0].plugin: unknown") == "excavations");
  CHECK(error_section("plugins: must be an object") == "plugins");
  CHECK(error_section("excavation 'drift': cannot read 'a.obj'") == "");
  CHECK(error_section("no key path here") == "");
}

TEST_CASE("an invalid model opens with its errors and the analysis waits for them",
          "[gui][model_errors]") {
  const fs::path home = test::fresh_app_home("gui_model_errors_home");
  App app(test::quiet_options());
  app.open(write_invalid_sphere(home).string());
  app.worker.wait();

  // Opened, not empty: the excavation is there with its mesh.
  const core::EntityId sphere = app.document.find_by_name(core::EntityKind::Excavation, "sphere");
  REQUIRE(sphere != core::kNoEntity);
  CHECK_FALSE(std::get<core::ExcavationData>(app.document.at(sphere).data).mesh.triangles.empty());
  CHECK(fs::equivalent(app.path, home / "invalid sphere.adit"));

  // Every error is listed, key path first, as `adit validate` words it.
  std::size_t material = 0, grids = 0;
  for (const ModelErrorList::Entry& entry : app.model_errors.entries()) {
    material += entry.section == "material";
    grids += entry.section == "grids";
  }
  CHECK(material == 2);  // E and nu
  CHECK(grids == 1);
  CHECK(app.show_model_errors);
  CHECK(logged(app, LogLevel::Error, "material.nu"));
  CHECK(logged(app, LogLevel::Error, "material.E"));

  app.run_analysis();
  CHECK_FALSE(app.worker.busy());
  CHECK_FALSE(app.has_solution());
  CHECK(logged(app, LogLevel::Error, "analysis not run: the model opened with 3 errors"));

  // Fixing the material settles both of its errors; undo brings them back.
  const core::MaterialSpec shown = app.document.settings().material;
  core::MaterialSpec fixed = shown;
  fixed.E = 42000.0;
  fixed.nu = 0.3;
  REQUIRE_FALSE(fixed == shown);  // differs from the defaults shown
  app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(fixed));
  CHECK(app.model_errors.entries().size() == 1);
  app.undo();
  CHECK(app.model_errors.entries().size() == 3);
  app.redo();
  REQUIRE(app.model_errors.entries().size() == 1);
  CHECK(app.model_errors.entries()[0].section == "grids");

  // A polyline set edit does not settle a grid's error; accepting does.
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>(
      "contour",
      core::PolylineSetData{{Polyline{"c", "", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true}}}));
  CHECK(app.model_errors.entries().size() == 1);
  app.model_errors.accept(0);
  CHECK(app.model_errors.empty());

  app.run_analysis();
  CHECK(app.worker.busy());  // now it runs
  app.worker.cancel();
  app.worker.wait();
}

TEST_CASE("a model whose surface file is missing opens without that surface, listed",
          "[gui][model_errors]") {
  const fs::path home = test::fresh_app_home("gui_model_errors_missing_home");
  const fs::path file = home / "missing.adit";
  std::ofstream(file) << R"({"format": "adit-model", "version": 1,
    "excavations": [{"name": "stope", "surface": "no_such_stope.obj"}]})";
  App app(test::quiet_options());
  app.open(file.string());
  app.worker.wait();
  CHECK(fs::equivalent(app.path, file));
  REQUIRE_FALSE(app.model_errors.empty());
  bool named = false;
  for (const ModelErrorList::Entry& entry : app.model_errors.entries())
    named |= entry.text.find("no_such_stope.obj") != std::string::npos;
  CHECK(named);
  app.run_analysis();
  CHECK_FALSE(app.has_solution());
}
