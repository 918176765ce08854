// `adit validate` reports the criterion mistakes that used to pass it and
// stop only `adit solve`: a parameter out of range, a choice not offered, a
// misspelt parameter name and an unknown criterion id, each with the key
// path in the model file, against the built Mohr-Coulomb and Drucker-Prager
// plugins.
#include "run_adit.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;

using adit::test::Run;

Run validate(const std::string& arguments) {
  return adit::test::run_adit("validate " + arguments);
}

// A model with a surface file beside it, in a folder removed at scope exit.
class ModelFolder {
 public:
  explicit ModelFolder(const std::string& materials) {
    std::random_device device;
    folder_ = fs::temp_directory_path() / ("adit-validate-plugins-" + std::to_string(device()));
    fs::create_directories(folder_);
    std::ofstream(folder_ / "a.obj") << "v 0 0 0\n";
    std::ofstream(folder_ / "m.adit") << R"({"format": "adit-model", "version": 1,
      "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
      "excavations": [{"name": "a", "surface": "a.obj"}], )"
                                      << materials << "}";
  }
  ~ModelFolder() {
    std::error_code ec;
    fs::remove_all(folder_, ec);
  }
  std::string model() const { return "'" + (folder_ / "m.adit").string() + "'"; }

 private:
  fs::path folder_;
};

bool has(const Run& run, const std::string& text) {
  return run.out.find(text) != std::string::npos;
}

}  // namespace

TEST_CASE("adit validate reports criterion parameters and ids by key path", "[cli][validate]") {
  const ModelFolder folder(R"(
    "material": {"E": 50000, "nu": 0.25, "criterion": {"plugin": "adit.failure_criterion.mohr_coulomb",
                 "parameters": {"friction_angle": 95, "cohesoin": 3}}},
    "materials": [{"name": "ore", "E": 40000, "nu": 0.2, "criterion": {"plugin": "adit.failure_criterion.drucker_prager",
                   "parameters": {"matching": "outer"}}},
                  {"name": "waste", "E": 40000, "nu": 0.2, "criterion": {"plugin": "mohr-colomb"}}])");
  const Run run = validate(folder.model());
  INFO(run.out);
  CHECK(run.exit_code == 1);
  // Each message: the key path, the criterion's id, the problem.
  CHECK(has(run, "material.criterion.parameters.friction_angle: "));
  CHECK(has(run, "parameter 'friction_angle' = 95 deg is outside its range [0, 89] deg"));
  CHECK(has(run, "material.criterion.parameters.cohesoin: "));
  CHECK(has(run, "unknown parameter 'cohesoin'; known: cohesion"));
  CHECK(has(run,
            "materials[0].criterion.parameters.matching: adit.failure_criterion.drucker_prager: "
            "parameter 'matching' = 'outer' is not one of its choices (circumscribed, middle, "
            "inscribed)"));
  CHECK(has(run, "materials[1].criterion.plugin: no failure criterion 'mohr-colomb'"));
  CHECK(has(run, "4 errors"));
}

TEST_CASE("adit validate accepts the criteria's parameters once --set corrects them",
          "[cli][validate]") {
  const ModelFolder folder(R"(
    "material": {"E": 50000, "nu": 0.25, "criterion": {"plugin": "adit.drucker_prager",
                 "parameters": {"matching": "outer", "friction_angle": 95}}})");
  CHECK(validate(folder.model()).exit_code == 1);
  const Run fixed =
      validate(folder.model() + " --set material.criterion.parameters.matching=middle" +
               " --set material.criterion.parameters.friction_angle=30");
  INFO(fixed.out);
  CHECK(fixed.exit_code == 0);
  CHECK(has(fixed, "valid"));
}
