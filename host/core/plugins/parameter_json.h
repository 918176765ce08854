// Parameter values and descriptions as JSON, for model files and
// `adit plugins --json`. Values map to plain JSON: numbers, booleans, strings.
#pragma once

#include <adit/parameters.h>

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace adit::core {

// {"element_size": 2.5, "refine": true, "method": "coarse"}
nlohmann::json values_to_json(const ParamValues& values);

// Reads an object written by values_to_json, typed and validated by the
// descriptions: missing names take their defaults, unknown names are an
// error, an integer stored as 3.0 is accepted. Errors name the parameter.
ParamValues values_from_json(const std::vector<ParamDesc>& descs, const nlohmann::json& object);

// Without descriptions (the plugin is not available): numbers with a
// fraction or exponent become reals, others integers.
ParamValues values_from_json_untyped(const nlohmann::json& object);

// {"name","type","default","min","max","unit","help","choices"}; infinite
// bounds are null.
nlohmann::json desc_to_json(const ParamDesc& desc);

}  // namespace adit::core
