// Reading visualizer parameters with their declared defaults, and declaring
// them briefly. A host may pass only the values the user changed.
#pragma once

#include <adit/parameters.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace adit::core {

inline double real_or(const ParamValues& p, const std::string& name, double fallback) {
  return p.has(name) ? p.real(name) : fallback;
}
inline long long integer_or(const ParamValues& p, const std::string& name, long long fallback) {
  return p.has(name) ? p.integer(name) : fallback;
}
inline bool boolean_or(const ParamValues& p, const std::string& name, bool fallback) {
  return p.has(name) ? p.boolean(name) : fallback;
}
inline std::string text_or(const ParamValues& p, const std::string& name, const std::string& fallback) {
  return p.has(name) ? p.text(name) : fallback;
}

// A number given as text, where empty text means "automatic": a Real
// parameter cannot say "unset" (its value must be finite). Accepts a
// number-valued parameter too.
double optional_real(const ParamValues& p, const std::string& name, double fallback);

inline ParamDesc real_param(std::string name, double value, std::string unit, std::string help,
                            double min = -std::numeric_limits<double>::infinity(),
                            double max = std::numeric_limits<double>::infinity()) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Real;
  d.default_value = value;
  d.min = min;
  d.max = max;
  d.unit = std::move(unit);
  d.help = std::move(help);
  return d;
}
inline ParamDesc integer_param(std::string name, long long value, double min, double max, std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Integer;
  d.default_value = value;
  d.min = min;
  d.max = max;
  d.help = std::move(help);
  return d;
}
inline ParamDesc boolean_param(std::string name, bool value, std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Boolean;
  d.default_value = value;
  d.help = std::move(help);
  return d;
}
inline ParamDesc text_param(std::string name, std::string value, std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Text;
  d.default_value = std::move(value);
  d.help = std::move(help);
  return d;
}
inline ParamDesc choice_param(std::string name, std::string value, std::vector<std::string> choices, std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Choice;
  d.default_value = std::move(value);
  d.choices = std::move(choices);
  d.help = std::move(help);
  return d;
}

}  // namespace adit::core
