// `adit validate`: exit 0 valid, 1 invalid, 2 unreadable; errors by key.
#include "temp_folder.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

using namespace adit::test;

namespace {

struct Run {
  int status = -1;
  std::string out;  // standard output only
};

Run validate(const std::string& arguments) {
  const std::string command =
      std::string(ADIT_BINARY_DIR) + "/bin/adit validate " + arguments + " 2>/dev/null";
  Run run;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int raw = ::pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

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
  CHECK(run.status == 0);
  CHECK(run.out.find("valid") != std::string::npos);
}

TEST_CASE("adit validate lists every error by key and exits 1", "[cli][validate]") {
  TempFolder folder;
  write_text(folder.file("m.adit"), R"({"format": "adit-model", "version": 1,
    "material": {"E": 50000, "nu": 0.5},
    "field_stress": {"sxx": 10},
    "excavations": [{"name": "a", "surface": "a.obj"}, {"name": "b", "surface": "stope.obj"}]})");
  const Run run = validate(quoted(folder.file("m.adit")));
  CHECK(run.status == 1);
  CHECK(run.out.find("material.nu: must be in [0, 0.5)") != std::string::npos);
  CHECK(run.out.find("excavations[0].surface: file not found: a.obj") != std::string::npos);
  CHECK(run.out.find("excavations[1].surface: file not found: stope.obj") != std::string::npos);
  CHECK(run.out.find("3 errors") != std::string::npos);

  const Run json = validate(quoted(folder.file("m.adit")) + " --json");
  CHECK(json.status == 1);
  CHECK(json.out.find("\"valid\": false") != std::string::npos);
  CHECK(json.out.find("excavations[1].surface: file not found: stope.obj") != std::string::npos);
}

TEST_CASE("adit validate applies --set", "[cli][validate]") {
  TempFolder folder;
  write_text(folder.file("a.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), kGood);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu=0.6").status == 1);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu=0.3").status == 0);
  CHECK(validate(quoted(folder.file("m.adit")) + " --set material.nu").status == 2);
}

TEST_CASE("adit validate exits 2 for unreadable input", "[cli][validate]") {
  TempFolder folder;
  CHECK(validate(quoted(folder.file("absent.adit"))).status == 2);
  write_text(folder.file("broken.adit"), "{\"format\": \"adit-model\", ");
  CHECK(validate(quoted(folder.file("broken.adit"))).status == 2);
  write_text(folder.file("newer.adit"), "{\"format\": \"adit-model\", \"version\": 99}");
  CHECK(validate(quoted(folder.file("newer.adit"))).status == 2);
  CHECK(validate("").status == 2);  // no MODEL: usage error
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
    CHECK(run.status == 0);
  }
  CHECK(models >= 1);
}
