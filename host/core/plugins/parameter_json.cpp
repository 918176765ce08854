#include "core/plugins/parameter_json.h"

#include "core/plugins/parameter_parsing.h"

#include <adit/error.h>

#include <nlohmann/json.hpp>

#include <cmath>

namespace adit::core {

namespace {

nlohmann::json value_to_json(const ParamValue& value) {
  if (auto d = std::get_if<double>(&value)) return *d;
  if (auto i = std::get_if<long long>(&value)) return *i;
  if (auto b = std::get_if<bool>(&value)) return *b;
  return std::get<std::string>(value);
}

nlohmann::json bound(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

ParamValue typed_value(const ParamDesc& desc, const nlohmann::json& item) {
  const std::string where = "parameter '" + desc.name + "'";
  ParamValue value;
  switch (desc.type) {
    case ParamType::Real:
      if (!item.is_number()) throw Error(where + " expects a number, got " + item.dump());
      value = item.get<double>();
      break;
    case ParamType::Integer:
      if (item.is_number_integer()) {
        value = item.get<long long>();
      } else if (item.is_number_float() && std::floor(item.get<double>()) == item.get<double>() &&
                 std::fabs(item.get<double>()) < 9.0e15) {
        value = static_cast<long long>(item.get<double>());
      } else {
        throw Error(where + " expects an integer, got " + item.dump());
      }
      break;
    case ParamType::Boolean:
      if (!item.is_boolean()) throw Error(where + " expects true or false, got " + item.dump());
      value = item.get<bool>();
      break;
    case ParamType::Text:
    case ParamType::Path:
    case ParamType::Choice:
      if (!item.is_string()) throw Error(where + " expects text, got " + item.dump());
      value = item.get<std::string>();
      break;
  }
  validate_value(desc, value);
  return value;
}

}  // namespace

nlohmann::json values_to_json(const ParamValues& values) {
  nlohmann::json object = nlohmann::json::object();
  for (const auto& [name, value] : values.all()) object[name] = value_to_json(value);
  return object;
}

ParamValues values_from_json(const std::vector<ParamDesc>& descs, const nlohmann::json& object) {
  if (!object.is_object()) throw Error("parameters must be a JSON object, got " + object.dump());
  ParamValues values = default_values(descs);
  for (const auto& [name, item] : object.items()) {
    const ParamDesc* desc = nullptr;
    for (const ParamDesc& d : descs)
      if (d.name == name) desc = &d;
    if (!desc) {
      std::string known;
      for (const ParamDesc& d : descs) known += (known.empty() ? "" : ", ") + d.name;
      throw Error("unknown parameter '" + name + "'; " +
                  (known.empty() ? std::string("it takes no parameters") : "known: " + known));
    }
    values.set(name, typed_value(*desc, item));
  }
  return values;
}

ParamValues values_from_json_untyped(const nlohmann::json& object) {
  if (!object.is_object()) throw Error("parameters must be a JSON object, got " + object.dump());
  ParamValues values;
  for (const auto& [name, item] : object.items()) {
    if (item.is_boolean()) values.set(name, item.get<bool>());
    else if (item.is_number_integer()) values.set(name, item.get<long long>());
    else if (item.is_number()) values.set(name, item.get<double>());
    else if (item.is_string()) values.set(name, item.get<std::string>());
    else throw Error("parameter '" + name + "' must be a number, true/false or text, got " + item.dump());
  }
  return values;
}

nlohmann::json desc_to_json(const ParamDesc& desc) {
  return {{"name", desc.name},
          {"type", param_type_name(desc.type)},
          {"default", value_to_json(desc.default_value)},
          {"min", bound(desc.min)},
          {"max", bound(desc.max)},
          {"unit", desc.unit},
          {"help", desc.help},
          {"choices", desc.choices}};
}

}  // namespace adit::core
