// The one way a plugin declares and reads its parameters. A component lists
// its parameters once (the helpers below); ParameterReader then reads each
// value by name against that list: a value the host did not pass takes the
// described default, a number outside its range or a choice not offered is
// refused, and so is a name the component does not describe. Errors are
// adit::Error naming the component and the parameter, so a typo in --param
// or in a model file never passes silently and a default is never written
// twice.
//
//   std::vector<ParamDesc> Mine::parameters() const {
//     return {real_param("size", 2.0, "m", "Edge length.", 1e-3, 1e3),
//             choice_param("method", "auto", {"auto", "lu"}, "Linear solver.")};
//   }
//   ... const ParameterReader p(*this, params);
//       const double size = p.real("size");
//       const std::string method = p.choice("method");
#pragma once

#include <adit/component.h>
#include <adit/error.h>
#include <adit/parameters.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace adit {

// ---------------------------------------------------------------- declaring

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
inline ParamDesc choice_param(std::string name, std::string value, std::vector<std::string> choices,
                              std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = ParamType::Choice;
  d.default_value = std::move(value);
  d.choices = std::move(choices);
  d.help = std::move(help);
  return d;
}

// ------------------------------------------------------------------ checking

namespace parameter_detail {

inline std::string format_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

inline std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

inline std::string known_names(const std::vector<ParamDesc>& described) {
  if (described.empty()) return "it takes no parameters";
  std::vector<std::string> names;
  for (const ParamDesc& d : described) names.push_back(d.name);
  return "known: " + joined(names);
}

inline const ParamDesc* find(const std::vector<ParamDesc>& described, const std::string& name) {
  for (const ParamDesc& d : described)
    if (d.name == name) return &d;
  return nullptr;
}

// The value a component reads: the given one, else the described default.
inline const ParamValue& value_of(const ParamDesc& desc, const ParamValues& given) {
  const auto it = given.all().find(desc.name);
  return it == given.all().end() ? desc.default_value : it->second;
}

inline std::optional<double> as_number(const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

// "" when the value fits its description, else why not (without the
// component's name). Text and Path values are checked when read.
inline std::string problem(const ParamDesc& desc, const ParamValue& v) {
  const std::string quoted = "parameter '" + desc.name + "'";
  switch (desc.type) {
    case ParamType::Real:
    case ParamType::Integer: {
      const std::optional<double> x = as_number(v);
      if (!x) return quoted + " is not a number";
      if (desc.type == ParamType::Integer && std::floor(*x) != *x) return quoted + " is not an integer";
      if (!(*x >= desc.min && *x <= desc.max)) {
        const std::string unit = desc.unit.empty() ? "" : " " + desc.unit;
        return quoted + " = " + format_number(*x) + unit + " is outside its range [" + format_number(desc.min) +
               ", " + format_number(desc.max) + "]" + unit;
      }
      return {};
    }
    case ParamType::Boolean:
      return std::holds_alternative<bool>(v) ? std::string() : quoted + " is not true or false";
    case ParamType::Choice: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return quoted + " is not text";
      for (const std::string& c : desc.choices)
        if (c == *s) return {};
      return quoted + " = '" + *s + "' is not one of its choices (" + joined(desc.choices) + ")";
    }
    case ParamType::Text:
    case ParamType::Path: return {};
  }
  return {};
}

}  // namespace parameter_detail

// Checks every given value against the descriptions (unknown names, types,
// ranges, choices) and throws adit::Error "<component>: ..." at the first
// problem. ParameterReader does this on construction; a host can call it to
// validate a model file before running anything.
inline void check_parameters(const std::string& component, const std::vector<ParamDesc>& described,
                             const ParamValues& given) {
  for (const auto& [name, value] : given.all()) {
    const ParamDesc* desc = parameter_detail::find(described, name);
    if (!desc)
      throw Error(component + ": unknown parameter '" + name + "'; " + parameter_detail::known_names(described));
    const std::string problem = parameter_detail::problem(*desc, value);
    if (!problem.empty()) throw Error(component + ": " + problem);
  }
}

// ------------------------------------------------------------------- reading

class ParameterReader {
 public:
  // `component` names the component in messages ("Mohr-Coulomb").
  ParameterReader(std::string component, std::vector<ParamDesc> described, ParamValues given)
      : component_(std::move(component)), described_(std::move(described)), given_(std::move(given)) {
    check_parameters(component_, described_, given_);
  }
  // Reads against the component's own parameters(), naming it by its id,
  // the name a user types in --plugin and model files.
  ParameterReader(const Component& component, const ParamValues& given)
      : ParameterReader(component.id(), component.parameters(), given) {}

  double real(const std::string& name) const { return *parameter_detail::as_number(checked(name, ParamType::Real)); }
  long long integer(const std::string& name) const {
    return static_cast<long long>(*parameter_detail::as_number(checked(name, ParamType::Integer)));
  }
  bool boolean(const std::string& name) const { return std::get<bool>(checked(name, ParamType::Boolean)); }
  std::string choice(const std::string& name) const {
    return std::get<std::string>(checked(name, ParamType::Choice));
  }
  // A Text or Path parameter.
  std::string text(const std::string& name) const {
    const ParamDesc& d = desc(name);
    if (d.type != ParamType::Text && d.type != ParamType::Path) misread(name, "text");
    const ParamValue& v = parameter_detail::value_of(d, given_);
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    throw Error(component_ + ": parameter '" + name + "' is not text");
  }
  // A Text parameter holding one number or nothing: a Real cannot say
  // "automatic" (its value must be finite), so "min"/"max" of a colour range
  // are text, empty for "the data's own". nullopt when empty.
  std::optional<double> optional_real(const std::string& name) const {
    const ParamDesc& d = desc(name);
    if (d.type != ParamType::Text) misread(name, "an optional number");
    const ParamValue& v = parameter_detail::value_of(d, given_);
    if (const std::optional<double> x = parameter_detail::as_number(v)) return x;
    const std::string text = std::get<std::string>(v);
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return std::nullopt;
    const std::size_t last = text.find_last_not_of(" \t");
    const std::string number = text.substr(first, last - first + 1);
    char* end = nullptr;
    const double x = std::strtod(number.c_str(), &end);
    if (end == number.c_str() || *end != '\0' || !std::isfinite(x))
      throw Error(component_ + ": parameter '" + name + "' = '" + text + "' is not one number or empty");
    return x;
  }

  const std::string& component() const { return component_; }
  const std::vector<ParamDesc>& described() const { return described_; }

 private:
  const ParamDesc& desc(const std::string& name) const {
    if (const ParamDesc* d = parameter_detail::find(described_, name)) return *d;
    throw Error(component_ + ": reads parameter '" + name + "', which it does not describe");
  }
  [[noreturn]] void misread(const std::string& name, const char* as) const {
    throw Error(component_ + ": reads parameter '" + name + "' as " + as + ", which its description does not say");
  }
  // The value of a parameter of type `type`; its default is checked too, so
  // a description whose default breaks its own range is caught.
  const ParamValue& checked(const std::string& name, ParamType type) const {
    const ParamDesc& d = desc(name);
    if (d.type != type) misread(name, type == ParamType::Real      ? "a real number"
                                      : type == ParamType::Integer ? "an integer"
                                      : type == ParamType::Boolean ? "true or false"
                                                                   : "a choice");
    const ParamValue& v = parameter_detail::value_of(d, given_);
    const std::string problem = parameter_detail::problem(d, v);
    if (!problem.empty()) throw Error(component_ + ": " + problem);
    return v;
  }

  std::string component_;
  std::vector<ParamDesc> described_;
  ParamValues given_;
};

}  // namespace adit
