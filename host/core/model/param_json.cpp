#include "core/model/param_json.h"

namespace adit::core {

nlohmann::ordered_json param_to_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return nlohmann::ordered_json(v); }, value);
}

nlohmann::ordered_json params_to_json(const ParamValues& values) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [name, value] : values.all()) out[name] = param_to_json(value);
  return out;
}

std::optional<ParamValue> param_from_json(const nlohmann::ordered_json& value) {
  if (value.is_boolean()) return ParamValue(value.get<bool>());
  if (value.is_number_integer()) {
    if (value.is_number_unsigned() && value.get<unsigned long long>() > 9223372036854775807ull)
      return std::nullopt;
    return ParamValue(value.get<long long>());
  }
  if (value.is_number_float()) return ParamValue(value.get<double>());
  if (value.is_string()) return ParamValue(value.get<std::string>());
  return std::nullopt;
}

}  // namespace adit::core
