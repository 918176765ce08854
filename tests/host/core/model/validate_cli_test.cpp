// `adit validate`: exit 0 valid, 1 invalid, 2 unreadable; errors by key.
#include "run_adit.h"
#include "temp_folder.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace adit::test;

namespace {

using adit::test::Run;

Run validate(const std::string& arguments) {
  return adit::test::run_adit("validate " + arguments);
}

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

const char* kGood = R"({"format": "adit-model", "version": 1,
  "material": {"E": 50000, "nu": 0.25},
  "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
  "excavations": [{"name": "a", "surface": "a.obj"}]})";

}  // namespace

TEST_CASE("adit validate accepts a good model", "[cli][validate]") {
  TempFolder folder;
  write_text(folder.file("a.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), kGood);
  const Run run = validate(quoted(folder.file("m.adit")));
  CHECK(run.exit_code == 0);
  CHECK(run.out.find("valid") != std::string::npos);
}

TEST_CASE("adit validate lists every error by key and exits 1", "[cli][validate]") {
  TempFolder folder;
  write_text(folder.file("m.adit"), R"({"format": "adit-model", "version": 1,
    "material": {"E": 50000, "nu": 0.5},
    "field_stress": {"sxx": 10},
    "excavations": [{"name": "a", "surface": "a.obj"}, {"name": "b", "surface": "stope.obj"}]})");
  const Run run = validate(quoted(folder.file("m.adit")));
  CHECK(run.exit_code == 1);
  CHECK(run.out.find("material.nu: must be in [0, 0.5)") != std::string::npos);
  CHECK(run.out.find("excavations[0].surface: file not found: a.obj") != std::string::npos);
  CHECK(run.out.find("excavations[1].surface: file not found: stope.obj") != std::string::npos);
  CHECK(run.out.find("3 errors") != std::string::npos);

  const Run json = validate(quoted(folder.file("m.adit")) + " --json");
  CHECK(json.exit_code == 1);
  CHECK(json.out.find("\"valid\": false") != std::string::npos);
  CHECK(json.out.find("excavations[1].surface: file not found: stope.obj") != std::string::npos);
}

TEST_CASE("adit validate applies --set", "[cli][validate]") {
  TempFolder folder;
  write_text(folder.file("a.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), kGood);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu=0.6").exit_code == 1);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu=0.3").exit_code == 0);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu").exit_code == 2);
}

TEST_CASE("adit validate exits 2 for unreadable input", "[cli][validate]") {
  TempFolder folder;
  CHECK(validate(quoted(folder.file("absent.adit"))).exit_code == 2);
  write_text(folder.file("broken.adit"), "{\"format\": \"adit-model\", ");
  CHECK(validate(quoted(folder.file("broken.adit"))).exit_code == 2);
  write_text(folder.file("newer.adit"), "{\"format\": \"adit-model\", \"version\": 99}");
  CHECK(validate(quoted(folder.file("newer.adit"))).exit_code == 2);
  CHECK(validate("").exit_code == 2);  // no MODEL: usage error
}

TEST_CASE("the bundled examples validate", "[cli][validate]") {
  // Every model in assets/examples (sphere.adit names surfaces/sphere.obj).
  const std::filesystem::path examples = std::filesystem::path(ADIT_SOURCE_DIR) / "assets/examples";
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(examples)) {
    if (entry.path().extension() != ".adit") continue;
    ++models;
    const Run run = validate(quoted(entry.path().string()));
    INFO(run.out);
    CHECK(run.exit_code == 0);
  }
  CHECK(models >= 1);
}
