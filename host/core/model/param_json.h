// Plugin parameter values as JSON objects: {"element_size": 0.5, "closed":
// true, "method": "quadtree"}. Integers stay integers (3), reals stay reals
// (3.0), so values round-trip with their types.
#pragma once

#include <adit/parameters.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace adit::core {

nlohmann::ordered_json params_to_json(const ParamValues& values);
nlohmann::ordered_json param_to_json(const ParamValue& value);
// nullopt when the JSON value is not a number, boolean or string.
std::optional<ParamValue> param_from_json(const nlohmann::ordered_json& value);

}  // namespace adit::core
