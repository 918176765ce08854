#include "core/plugins/parameter_parsing.h"

#include <adit/error.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace adit::core {

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string trim(const std::string& text) {
  auto begin = std::find_if_not(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); });
  auto end = std::find_if_not(text.rbegin(), text.rend(), [](unsigned char c) { return std::isspace(c); }).base();
  return begin < end ? std::string(begin, end) : std::string();
}

[[noreturn]] void fail(const ParamDesc& desc, const std::string& what) {
  throw Error("parameter '" + desc.name + "': " + what);
}

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  return out.str();
}

const ParamDesc* find_desc(const std::vector<ParamDesc>& descs, const std::string& name) {
  for (const ParamDesc& d : descs)
    if (d.name == name) return &d;
  return nullptr;
}

std::string known_names(const std::vector<ParamDesc>& descs) {
  if (descs.empty()) return "it takes no parameters";
  std::string text = "known: ";
  for (std::size_t i = 0; i < descs.size(); ++i) text += (i ? ", " : "") + descs[i].name;
  return text;
}

void check_range(const ParamDesc& desc, double value) {
  if (!std::isfinite(value)) fail(desc, number_text(value) + " is not a finite number");
  if (value < desc.min || value > desc.max) {
    std::string range = "[" + number_text(desc.min) + ", " + number_text(desc.max) + "]";
    fail(desc, number_text(value) + (desc.unit.empty() ? "" : " " + desc.unit) + " is outside " + range);
  }
}

}  // namespace

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::Text: return "text";
    case ParamType::Choice: return "choice";
    case ParamType::Path: return "path";
  }
  return "unknown";
}

ParamValues default_values(const std::vector<ParamDesc>& descs) {
  ParamValues values;
  for (const ParamDesc& d : descs) values.set(d.name, d.default_value);
  return values;
}

ParamValue parse_value(const ParamDesc& desc, const std::string& raw) {
  const std::string text = trim(raw);
  ParamValue value;
  switch (desc.type) {
    case ParamType::Real: {
      char* end = nullptr;
      errno = 0;
      double number = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE) fail(desc, "'" + raw + "' is not a number");
      value = number;
      break;
    }
    case ParamType::Integer: {
      char* end = nullptr;
      errno = 0;
      long long number = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE) fail(desc, "'" + raw + "' is not an integer");
      value = number;
      break;
    }
    case ParamType::Boolean: {
      const std::string word = lower(text);
      if (word == "true" || word == "1" || word == "yes" || word == "on") value = true;
      else if (word == "false" || word == "0" || word == "no" || word == "off") value = false;
      else fail(desc, "'" + raw + "' is not true or false");
      break;
    }
    case ParamType::Choice:
    case ParamType::Text:
    case ParamType::Path:
      value = desc.type == ParamType::Choice ? text : raw;
      break;
  }
  validate_value(desc, value);
  return value;
}

void validate_value(const ParamDesc& desc, const ParamValue& value) {
  switch (desc.type) {
    case ParamType::Real:
      if (auto d = std::get_if<double>(&value)) return check_range(desc, *d);
      if (auto i = std::get_if<long long>(&value)) return check_range(desc, static_cast<double>(*i));
      fail(desc, "expects a number");
    case ParamType::Integer:
      if (auto i = std::get_if<long long>(&value)) return check_range(desc, static_cast<double>(*i));
      fail(desc, "expects an integer");
    case ParamType::Boolean:
      if (std::holds_alternative<bool>(value)) return;
      fail(desc, "expects true or false");
    case ParamType::Text:
    case ParamType::Path:
      if (std::holds_alternative<std::string>(value)) return;
      fail(desc, "expects text");
    case ParamType::Choice: {
      auto s = std::get_if<std::string>(&value);
      if (!s) fail(desc, "expects one of its choices");
      if (std::find(desc.choices.begin(), desc.choices.end(), *s) != desc.choices.end()) return;
      std::string list;
      for (std::size_t i = 0; i < desc.choices.size(); ++i) list += (i ? ", " : "") + desc.choices[i];
      fail(desc, "'" + *s + "' is not one of: " + (list.empty() ? "(no choices)" : list));
    }
  }
}

void apply_assignment(const std::vector<ParamDesc>& descs, ParamValues& values,
                      const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("'" + assignment + "' is not of the form name=value");
  const std::string name = trim(assignment.substr(0, eq));
  const ParamDesc* desc = find_desc(descs, name);
  if (!desc) throw Error("unknown parameter '" + name + "'; " + known_names(descs));
  values.set(name, parse_value(*desc, assignment.substr(eq + 1)));
}

ParamValues values_from_assignments(const std::vector<ParamDesc>& descs,
                                    const std::vector<std::string>& assignments) {
  ParamValues values = default_values(descs);
  for (const std::string& a : assignments) apply_assignment(descs, values, a);
  return values;
}

void validate_values(const std::vector<ParamDesc>& descs, const ParamValues& values) {
  for (const ParamDesc& d : descs) {
    if (!values.has(d.name)) throw Error("parameter '" + d.name + "' is missing");
    validate_value(d, values.all().at(d.name));
  }
  for (const auto& [name, value] : values.all()) {
    (void)value;
    if (!find_desc(descs, name)) throw Error("unknown parameter '" + name + "'; " + known_names(descs));
  }
}

std::string format_value(const ParamValue& value) {
  if (auto d = std::get_if<double>(&value)) return number_text(*d);
  if (auto i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (auto b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

}  // namespace adit::core
