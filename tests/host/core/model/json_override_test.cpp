#include "core/model/json_override.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using adit::Error;
using adit::core::apply_override;
using nlohmann::ordered_json;

namespace {
ordered_json sample() {
  return ordered_json::parse(R"({"material": {"E": 1000, "nu": 0.2},
    "excavations": [{"name": "a", "surface": "a.obj"}, {"name": "b", "surface": "b.obj"}]})");
}

std::string error_of(ordered_json& j, const std::string& assignment) {
  try {
    apply_override(j, assignment);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("overrides replace numbers, strings and nested values", "[override]") {
  ordered_json j = sample();
  apply_override(j, "material.E=50000");
  CHECK(j["material"]["E"].is_number_integer());
  CHECK(j["material"]["E"] == 50000);
  apply_override(j, "material.nu=0.3");
  CHECK(j["material"]["nu"] == 0.3);
  apply_override(j, "excavations[1].surface=stope 2.obj");
  CHECK(j["excavations"][1]["surface"] == "stope 2.obj");
  apply_override(j, "excavations[0].name=\"007\"");  // quoted: stays a string
  CHECK(j["excavations"][0]["name"] == "007");
  apply_override(j, "grid_origin=[1, 2, 3]");
  CHECK(j["grid_origin"] == ordered_json::array({1, 2, 3}));
  apply_override(j, "flag=true");
  CHECK(j["flag"] == true);
}

TEST_CASE("overrides create missing object keys on the way", "[override]") {
  ordered_json j = sample();
  apply_override(j, "analysis.parameters.tolerance=1e-8");
  CHECK(j["analysis"]["parameters"]["tolerance"] == 1e-8);
  apply_override(j, "field_stress.sxx=30");
  CHECK(j["field_stress"]["sxx"] == 30);
}

TEST_CASE("override errors name the assignment and the path", "[override]") {
  ordered_json j = sample();
  CHECK(error_of(j, "material.E") == "--set material.E: expected key=value");
  CHECK(error_of(j, "excavations[2].surface=x.obj") ==
        "--set excavations[2].surface=x.obj: excavations[2] does not exist (the list has 2 "
        "entries)");
  CHECK(error_of(j, "material[0]=1") == "--set material[0]=1: material is not a list");
  CHECK(error_of(j, "material.E.x=1") == "--set material.E.x=1: material.E is not an object");
  CHECK(error_of(j, "excavations[x]=1").find("bad index") != std::string::npos);
  CHECK(error_of(j, "material..E=1").find("empty key") != std::string::npos);
  CHECK(error_of(j, "=1").find("empty key") != std::string::npos);
  // Nothing was changed by the failed assignments.
  CHECK(j == sample());
}
