// Parameter values from "name=value" text: parsed by type, checked against
// range and choices, and every error names the parameter.
#include "core/plugins/parameter_parsing.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace adit;
using namespace adit::core;

namespace {

std::vector<ParamDesc> descs() {
  return {
      {"element_size", ParamType::Real, 2.5, 0.01, 100.0, "m", "Target edge length.", {}},
      {"iterations", ParamType::Integer, 10LL, 1, 1000, "", "How many passes.", {}},
      {"refine", ParamType::Boolean, false, -std::numeric_limits<double>::infinity(),
       std::numeric_limits<double>::infinity(), "", "Refine near edges.", {}},
      {"method", ParamType::Choice, std::string("coarse"), 0, 0, "", "Which method.", {"coarse", "fine"}},
      {"label", ParamType::Text, std::string("roof"), 0, 0, "", "A name.", {}},
  };
}

}  // namespace

TEST_CASE("defaults come from the descriptions") {
  ParamValues v = default_values(descs());
  CHECK(v.real("element_size") == 2.5);
  CHECK(v.integer("iterations") == 10);
  CHECK_FALSE(v.boolean("refine"));
  CHECK(v.text("method") == "coarse");
  CHECK_NOTHROW(validate_values(descs(), v));
}

TEST_CASE("assignments are parsed by type and applied over the defaults") {
  ParamValues v = values_from_assignments(
      descs(), {"element_size=0.5", "iterations= 20", "refine=yes", "method=fine", "label=a = b"});
  CHECK(v.real("element_size") == 0.5);
  CHECK(v.integer("iterations") == 20);
  CHECK(v.boolean("refine"));
  CHECK(v.text("method") == "fine");
  CHECK(v.text("label") == "a = b");  // only the first '=' separates
  CHECK(values_from_assignments(descs(), {"element_size=1e-1"}).real("element_size") == 0.1);
  for (const char* word : {"true", "1", "on", "YES"}) CHECK(parse_value(descs()[2], word) == ParamValue(true));
  for (const char* word : {"false", "0", "off", "No"}) CHECK(parse_value(descs()[2], word) == ParamValue(false));
}

TEST_CASE("bad values are errors naming the parameter") {
  const auto d = descs();
  CHECK_THROWS_WITH(parse_value(d[0], "abc"), "parameter 'element_size': 'abc' is not a number");
  CHECK_THROWS_WITH(parse_value(d[0], "2.5m"), "parameter 'element_size': '2.5m' is not a number");
  CHECK_THROWS_WITH(parse_value(d[0], ""), "parameter 'element_size': '' is not a number");
  CHECK_THROWS_WITH(parse_value(d[0], "500"), "parameter 'element_size': 500 m is outside [0.01, 100]");
  CHECK_THROWS_WITH(parse_value(d[0], "nan"), Catch::Contains("parameter 'element_size'") && Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(parse_value(d[0], "1e999"), "parameter 'element_size': '1e999' is not a number");
  CHECK_THROWS_WITH(parse_value(d[1], "2.5"), "parameter 'iterations': '2.5' is not an integer");
  CHECK_THROWS_WITH(parse_value(d[1], "0"), "parameter 'iterations': 0 is outside [1, 1000]");
  CHECK_THROWS_WITH(parse_value(d[2], "maybe"), "parameter 'refine': 'maybe' is not true or false");
  CHECK_THROWS_WITH(parse_value(d[3], "medium"), "parameter 'method': 'medium' is not one of: coarse, fine");
}

TEST_CASE("unknown names and malformed assignments are errors listing what is known") {
  CHECK_THROWS_WITH(values_from_assignments(descs(), {"size=3"}),
                    "unknown parameter 'size'; known: element_size, iterations, refine, method, label");
  CHECK_THROWS_WITH(values_from_assignments(descs(), {"element_size"}), "'element_size' is not of the form name=value");
  CHECK_THROWS_WITH(values_from_assignments(descs(), {"=3"}), "'=3' is not of the form name=value");
  CHECK_THROWS_WITH(values_from_assignments({}, {"a=1"}), "unknown parameter 'a'; it takes no parameters");
}

TEST_CASE("validate_values finds missing, unknown and mistyped values") {
  ParamValues v = default_values(descs());
  v.set("extra", 1.0);
  CHECK_THROWS_WITH(validate_values(descs(), v), Catch::Contains("unknown parameter 'extra'"));
  ParamValues missing;
  CHECK_THROWS_WITH(validate_values(descs(), missing), "parameter 'element_size' is missing");
  ParamValues wrong = default_values(descs());
  wrong.set("iterations", std::string("ten"));
  CHECK_THROWS_WITH(validate_values(descs(), wrong), "parameter 'iterations': expects an integer");
}

TEST_CASE("format_value writes what parse_value reads back") {
  for (const ParamDesc& d : descs()) {
    INFO(d.name);
    CHECK(parse_value(d, format_value(d.default_value)) == d.default_value);
  }
  CHECK(format_value(0.1) == "0.1");
  CHECK(format_value(ParamValue(1e-300)) == "1e-300");
}
