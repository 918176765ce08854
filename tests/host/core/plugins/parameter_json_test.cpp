// Parameter values and descriptions as JSON (model files, plugins --json).
#include "core/plugins/parameter_json.h"
#include "core/plugins/parameter_parsing.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <limits>

using namespace adit;
using namespace adit::core;
using nlohmann::json;

namespace {

std::vector<ParamDesc> descs() {
  return {{"element_size", ParamType::Real, 2.5, 0.01, 100.0, "m", "Target edge length.", {}},
          {"iterations", ParamType::Integer, 10LL, 1, 1000, "", "How many passes.", {}},
          {"refine", ParamType::Boolean, false, -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), "", "Refine near edges.", {}},
          {"method", ParamType::Choice, std::string("coarse"), 0, 0, "", "Which method.", {"coarse", "fine"}}};
}

}  // namespace

TEST_CASE("values round-trip through JSON with their types") {
  ParamValues v = values_from_assignments(descs(), {"element_size=0.1", "iterations=7", "refine=true", "method=fine"});
  json j = values_to_json(v);
  CHECK(j == json::parse(R"({"element_size":0.1,"iterations":7,"refine":true,"method":"fine"})"));
  ParamValues back = values_from_json(descs(), json::parse(j.dump()));
  CHECK(back.all() == v.all());
  ParamValues untyped = values_from_json_untyped(json::parse(j.dump()));
  CHECK(untyped.all() == v.all());
}

TEST_CASE("reading JSON fills defaults, accepts 3.0 as an integer and names bad parameters") {
  ParamValues v = values_from_json(descs(), json::parse(R"({"iterations": 3.0})"));
  CHECK(v.integer("iterations") == 3);
  CHECK(std::holds_alternative<long long>(v.all().at("iterations")));
  CHECK(v.real("element_size") == 2.5);
  CHECK_THROWS_WITH(values_from_json(descs(), json::parse(R"({"iterations": 3.5})")),
                    "parameter 'iterations' expects an integer, got 3.5");
  CHECK_THROWS_WITH(values_from_json(descs(), json::parse(R"({"refine": "yes"})")),
                    "parameter 'refine' expects true or false, got \"yes\"");
  CHECK_THROWS_WITH(values_from_json(descs(), json::parse(R"({"element_size": 1000})")),
                    "parameter 'element_size': 1000 m is outside [0.01, 100]");
  CHECK_THROWS_WITH(values_from_json(descs(), json::parse(R"({"colour": 1})")), Catch::Contains("unknown parameter 'colour'"));
  CHECK_THROWS_WITH(values_from_json(descs(), json::parse("[1]")), Catch::Contains("must be a JSON object"));
  CHECK_THROWS_WITH(values_from_json_untyped(json::parse(R"({"a": [1]})")), Catch::Contains("parameter 'a'"));
}

TEST_CASE("descriptions as JSON: infinite bounds are null") {
  json j = desc_to_json(descs()[2]);
  CHECK(j["name"] == "refine");
  CHECK(j["type"] == "boolean");
  CHECK(j["default"] == false);
  CHECK(j["min"].is_null());
  CHECK(j["max"].is_null());
  json k = desc_to_json(descs()[3]);
  CHECK(k["choices"] == json::array({"coarse", "fine"}));
  CHECK(desc_to_json(descs()[0])["min"] == 0.01);
}
