// Model files are written by format_json: compact scalar lists, one key per
// line, and a clear refusal (naming the value) of text that is not UTF-8.
#include "core/model/json_format.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

TEST_CASE("format_json writes one key per line and scalar lists on one line") {
  const nlohmann::ordered_json value = {{"name", "box"}, {"size", {6.0, 6.0, 0.5}}, {"nested", {{"a", 1}}}};
  CHECK(adit::core::format_json(value) ==
        "{\n  \"name\": \"box\",\n  \"size\": [6.0, 6.0, 0.5],\n  \"nested\": {\n    \"a\": 1\n  }\n}\n");
  CHECK(nlohmann::ordered_json::parse(adit::core::format_json(value)) == value);
}

TEST_CASE("format_json refuses text that is not UTF-8, naming where it is") {
  nlohmann::ordered_json value;
  value["excavations"] = nlohmann::ordered_json::array();
  value["excavations"].push_back({{"name", "cavern"}, {"surface", std::string("cav\xff" "ern.obj")}});
  CHECK_THROWS_WITH(adit::core::format_json(value), Catch::Contains("excavations[0].surface") &&
                                                        Catch::Contains("not UTF-8") &&
                                                        Catch::Contains("cav\xef\xbf\xbd" "ern.obj"));
  value["excavations"][0]["surface"] = "cavern.obj";
  value["tags"] = {"fine", std::string("\xc3")};  // a cut-off two-byte sequence in a list
  CHECK_THROWS_WITH(adit::core::format_json(value), Catch::Contains("tags[1]"));
}
