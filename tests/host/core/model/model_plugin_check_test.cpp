// check_model_plugins against plugin descriptions written here (the
// parameters of the shipped Mohr-Coulomb, Drucker-Prager, extrusion mesher,
// BEM solver and a visualizer, as the registry would list them): each
// problem is one error under the model file's own key path.
#include "core/model/model_plugin_check.h"

#include <adit/parameter_reading.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace adit;
using namespace adit::core;

namespace {

ComponentEntry entry(Kind kind, std::string id, std::string plugin_id,
                     std::vector<ParamDesc> parameters) {
  ComponentEntry e;
  e.kind = kind;
  e.id = std::move(id);
  e.plugin_id = std::move(plugin_id);
  e.parameters = std::move(parameters);
  return e;
}

std::vector<ComponentEntry> components() {
  std::vector<ComponentEntry> list;
  list.push_back(entry(Kind::FailureCriterion, "adit.failure_criterion.mohr_coulomb",
                       "adit.mohr_coulomb",
                       {real_param("cohesion", 2.0, "MPa", "c", 0.0, 1000.0),
                        real_param("friction_angle", 35.0, "deg", "phi", 0.0, 89.0),
                        boolean_param("tension_cutoff", false, "cutoff")}));
  list.push_back(entry(
      Kind::FailureCriterion, "adit.failure_criterion.drucker_prager", "adit.drucker_prager",
      {real_param("cohesion", 2.0, "MPa", "c", 0.0, 1000.0),
       choice_param("matching", "inscribed", {"circumscribed", "middle", "inscribed"}, "m")}));
  list.push_back(entry(Kind::Mesher, "adit.mesher.extrusion", "adit.extrusion_mesher",
                       {real_param("length", 10.0, "m", "l", 1e-3, 1e5)}));
  list.push_back(entry(Kind::Solver, "adit.solver.bem", "adit.bem_solver",
                       {integer_param("threads", 0, 0, 256, "t")}));
  list.push_back(entry(Kind::Visualizer, "adit.visualizer.wall_contours", "adit.wall_contours",
                       {choice_param("scalar", "sigma1", {"sigma1", "sigma3"}, "s")}));
  ComponentEntry importer = entry(Kind::Importer, "adit.importer.surface", "adit.surface_io",
                                  {boolean_param("weld", true, "w")});
  importer.extensions = {".obj"};
  list.push_back(importer);
  return list;
}

std::vector<std::string> errors_of(const std::string& json) {
  ModelDiagnostics diagnostics;
  check_model_plugins(ModelJson::parse(json), components(), diagnostics);
  return diagnostics.errors;
}

// The one error that starts with `path`; fails the test unless there is exactly one.
std::string error_at(const std::vector<std::string>& errors, const std::string& path) {
  std::vector<std::string> found;
  for (const std::string& e : errors)
    if (e.rfind(path + ": ", 0) == 0) found.push_back(e);
  INFO("errors: " << errors.size() << (errors.empty() ? "" : ", first: " + errors.front()));
  REQUIRE(found.size() == 1);
  return found.front();
}

}  // namespace

TEST_CASE("a model whose plugins and parameters fit their descriptions has no plugin errors") {
  CHECK(errors_of(R"({"material": {"criterion": {"plugin": "adit.failure_criterion.mohr_coulomb",
                        "parameters": {"cohesion": 10, "friction_angle": 30.0, "tension_cutoff": true}}},
                      "materials": [{"name": "ore", "criterion": {"plugin": "adit.drucker_prager",
                        "parameters": {"matching": "middle"}}}],
                      "excavations": [{"name": "a", "recipe": [{"plugin": "adit.mesher.extrusion",
                        "parameters": {"length": 5}}]}],
                      "datasets": [{"name": "d", "file": "x.OBJ", "parameters": {"weld": false}}],
                      "visuals": [{"plugin": "adit.visualizer.wall_contours", "parameters": {"scalar": "sigma3"}}],
                      "analysis": {"parameters": {"threads": 2}}})")
            .empty());
}

TEST_CASE("the four criterion mistakes adit solve used to be first to catch, each under its key") {
  const std::vector<std::string> out_of_range = errors_of(
      R"({"material": {"criterion": {"plugin": "adit.failure_criterion.mohr_coulomb", "parameters": {"friction_angle": 95}}}})");
  CHECK_THAT(error_at(out_of_range, "material.criterion.parameters.friction_angle"),
             Catch::Contains("outside its range [0, 89] deg"));

  const std::vector<std::string> unknown_choice = errors_of(
      R"({"material": {"criterion": {"plugin": "adit.failure_criterion.drucker_prager", "parameters": {"matching": "outer"}}}})");
  CHECK_THAT(error_at(unknown_choice, "material.criterion.parameters.matching"),
             Catch::Contains("'outer'") && Catch::Contains("circumscribed, middle, inscribed"));

  const std::vector<std::string> misspelt = errors_of(
      R"({"material": {"criterion": {"plugin": "adit.failure_criterion.mohr_coulomb", "parameters": {"cohesoin": 3}}}})");
  CHECK_THAT(error_at(misspelt, "material.criterion.parameters.cohesoin"),
             Catch::Contains("unknown parameter 'cohesoin'") && Catch::Contains("known: cohesion"));

  const std::vector<std::string> unknown_id = errors_of(
      R"({"material": {"criterion": {"plugin": "mohr-colomb", "parameters": {"cohesion": 3}}}})");
  CHECK(unknown_id.size() == 1);
  CHECK_THAT(error_at(unknown_id, "material.criterion.plugin"),
             Catch::Contains("'mohr-colomb'") &&
                 Catch::Contains(
                     "adit.failure_criterion.mohr_coulomb, adit.failure_criterion.drucker_prager"));
}

TEST_CASE("every bad value is reported, in every place a model names a plugin") {
  const std::vector<std::string> errors = errors_of(R"({
      "material": {"criterion": {"plugin": "adit.failure_criterion.mohr_coulomb", "parameters": {"cohesion": -1, "tension_cutoff": 1}}},
      "materials": [{"name": "a"}, {"name": "b", "criterion": {"plugin": "adit.failure_criterion.mohr_coulomb",
                                                                "parameters": {"friction_angle": "steep"}}}],
      "excavations": [{"name": "x", "surface": "x.obj", "importer": "dxf"},
                      {"name": "y", "recipe": [{"plugin": "adit.mesher.extrusion"}, {"plugin": "adit.mesher.extrusion",
                                                  "parameters": {"lenght": 3}}, {"plugin": "adit.mesher.skin"}]}],
      "datasets": [{"name": "d", "file": "quakes.csv"}],
      "visuals": [{"plugin": "adit.visualizer.wall_contours", "parameters": {"scalar": "sigma2"}}, {"plugin": "glyphs"}],
      "analysis": {"solver": "fem", "parameters": {"threads": 1}}})");
  CHECK_THAT(error_at(errors, "material.criterion.parameters.cohesion"),
             Catch::Contains("outside its range"));
  CHECK_THAT(error_at(errors, "material.criterion.parameters.tension_cutoff"),
             Catch::Contains("true or false"));
  CHECK_THAT(error_at(errors, "materials[1].criterion.parameters.friction_angle"),
             Catch::Contains("not a number"));
  CHECK_THAT(error_at(errors, "excavations[0].importer"), Catch::Contains("no importer 'dxf'"));
  CHECK_THAT(error_at(errors, "excavations[1].recipe[1].parameters.lenght"),
             Catch::Contains("unknown parameter"));
  CHECK_THAT(error_at(errors, "excavations[1].recipe[2].plugin"),
             Catch::Contains("no mesher 'adit.mesher.skin'"));
  CHECK_THAT(error_at(errors, "datasets[0].file"), Catch::Contains("no importer reads '.csv'"));
  CHECK_THAT(error_at(errors, "visuals[0].parameters.scalar"), Catch::Contains("'sigma2'"));
  CHECK_THAT(error_at(errors, "visuals[1].plugin"),
             Catch::Contains("no visualizer 'glyphs'; available: adit.visualizer.wall_contours"));
  CHECK_THAT(error_at(errors, "analysis.solver"),
             Catch::Contains("no solver 'fem'; available: adit.solver.bem"));
  CHECK(errors.size() == 10);
}

TEST_CASE("the solver's parameters are checked against the only solver when the model names none") {
  CHECK_THAT(error_at(errors_of(R"({"analysis": {"parameters": {"threads": 1000}}})"),
                      "analysis.parameters.threads"),
             Catch::Contains("outside its range"));
  CHECK_THAT(error_at(errors_of(R"({"analysis": {"parameters": {"thread": 2}}})"),
                      "analysis.parameters.thread"),
             Catch::Contains("unknown parameter 'thread'"));
}

TEST_CASE("shapes the model reader refuses are left to its errors") {
  CHECK(
      errors_of(R"({"material": {"criterion": {"plugin": 3}}, "excavations": [5, {"recipe": "no"}],
                      "visuals": {"plugin": "x"}, "analysis": {"parameters": {"threads": [1]}}})")
          .empty());
  // Not an object at all: nothing to check.
  CHECK(errors_of("[1, 2]").empty());
}
