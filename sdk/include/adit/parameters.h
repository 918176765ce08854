// Parameters are described, not hard-coded: each component lists what it
// takes so the host can draw a form, parse --param name=value and store the
// values in the model file without knowing the component.
#pragma once

#include <adit/error.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace adit {

enum class ParamType { Real, Integer, Boolean, Text, Choice, Path };

using ParamValue = std::variant<double, long long, bool, std::string>;

struct ParamDesc {
  std::string name;  // key in files and on the command line: "element_size"
  ParamType type = ParamType::Real;
  ParamValue default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();  // Real, Integer
  double max = std::numeric_limits<double>::infinity();
  std::string unit;                  // "m", "MPa", "deg", "" for none
  std::string help;                  // one sentence for tooltips and --help
  std::vector<std::string> choices;  // Choice only
};

// Values by name. Getters throw adit::Error naming the parameter when it is
// missing or has another type, so a plugin never reads garbage.
class ParamValues {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, ParamValue>& all() const { return values_; }

  double real(const std::string& name) const {
    const ParamValue& v = at(name);
    if (auto d = std::get_if<double>(&v)) return *d;
    if (auto i = std::get_if<long long>(&v)) return static_cast<double>(*i);
    throw Error("parameter '" + name + "' is not a number");
  }
  long long integer(const std::string& name) const {
    const ParamValue& v = at(name);
    if (auto i = std::get_if<long long>(&v)) return *i;
    if (auto d = std::get_if<double>(&v); d && std::floor(*d) == *d) return static_cast<long long>(*d);
    throw Error("parameter '" + name + "' is not an integer");
  }
  bool boolean(const std::string& name) const {
    if (auto b = std::get_if<bool>(&at(name))) return *b;
    throw Error("parameter '" + name + "' is not true or false");
  }
  const std::string& text(const std::string& name) const {
    if (auto s = std::get_if<std::string>(&at(name))) return *s;
    throw Error("parameter '" + name + "' is not text");
  }

 private:
  const ParamValue& at(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw Error("parameter '" + name + "' is missing");
    return it->second;
  }
  std::map<std::string, ParamValue> values_;
};

}  // namespace adit
