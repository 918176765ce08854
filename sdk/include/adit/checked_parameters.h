// Reads a component's parameters against their descriptions: a missing value
// takes its default, an unknown name or an out-of-range value is refused with
// an adit::Error naming the parameter, so a typo in --set never passes
// silently.
#pragma once

#include <adit/error.h>
#include <adit/parameters.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace adit {

// The description of a Real parameter in one call.
inline ParamDesc real_parameter(const char* name, double value, double min, double max,
                                const char* unit, const char* help) {
  ParamDesc desc;
  desc.name = name;
  desc.default_value = value;
  desc.min = min;
  desc.max = max;
  desc.unit = unit;
  desc.help = help;
  return desc;
}

inline std::string format_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

inline void refuse_unknown(const std::string& criterion, const std::vector<ParamDesc>& described,
                           const ParamValues& values) {
  for (const auto& entry : values.all()) {
    bool known = false;
    for (const ParamDesc& desc : described) known = known || desc.name == entry.first;
    if (!known) throw Error(criterion + ": unknown parameter '" + entry.first + "'");
  }
}

inline const ParamDesc& described(const std::vector<ParamDesc>& descs, const std::string& name) {
  for (const ParamDesc& desc : descs)
    if (desc.name == name) return desc;
  throw Error("undescribed parameter '" + name + "'");
}

inline double checked_real(const std::string& criterion, const std::vector<ParamDesc>& descs,
                           const ParamValues& values, const std::string& name) {
  const ParamDesc& desc = described(descs, name);
  const double value = values.has(name) ? values.real(name) : std::get<double>(desc.default_value);
  if (!(value >= desc.min && value <= desc.max))
    throw Error(criterion + ": parameter '" + name + "' = " + format_number(value) + " " + desc.unit +
                " is outside its range [" + format_number(desc.min) + ", " + format_number(desc.max) +
                "] " + desc.unit);
  return value;
}

inline bool checked_boolean(const std::vector<ParamDesc>& descs, const ParamValues& values,
                            const std::string& name) {
  const ParamDesc& desc = described(descs, name);
  return values.has(name) ? values.boolean(name) : std::get<bool>(desc.default_value);
}

}  // namespace adit
