#include "core/conformance/generic_checks.h"

#include "core/plugins/parameter_parsing.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace adit::core::conformance {

namespace {

bool has_space_or_control(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) || std::iscntrl(c); });
}

bool type_matches(const ParamDesc& d) {
  switch (d.type) {
    case ParamType::Real: return std::holds_alternative<double>(d.default_value) || std::holds_alternative<long long>(d.default_value);
    case ParamType::Integer: return std::holds_alternative<long long>(d.default_value);
    case ParamType::Boolean: return std::holds_alternative<bool>(d.default_value);
    default: return std::holds_alternative<std::string>(d.default_value);
  }
}

// One check over every parameter: passes when problem() is empty for all,
// otherwise fails naming the first parameter at fault.
template <class Problem>
void check_parameters(const std::vector<ParamDesc>& descs, const std::string& check, Report& report,
                      Problem problem) {
  for (const ParamDesc& d : descs) {
    std::string what = problem(d);
    if (!what.empty()) {
      report.fail(check, "parameter '" + d.name + "': " + what);
      return;
    }
  }
  report.pass(check);
}

}  // namespace

void check_library(const LibraryEntry& library, const std::vector<ComponentEntry>& components,
                   Report& report) {
  report.set_component("");
  report.expect(!components.empty(), "library: registers at least one component",
                library.path + " registered nothing");
  std::set<std::string> ids;
  std::string duplicate;
  for (const ComponentEntry& c : components)
    if (!ids.insert(c.id).second) duplicate = c.id;
  report.expect(duplicate.empty(), "library: component ids are unique", "'" + duplicate + "' appears twice");
}

void check_component(const ComponentEntry& entry, const ComponentFactory& make, Report& report) {
  report.set_component(entry.id);
  report.expect(!entry.id.empty(), "generic: id is not empty", "empty id");
  report.expect(!has_space_or_control(entry.id), "generic: id has no spaces (it is typed on command lines)",
                "id '" + entry.id + "'");
  report.expect(!entry.name.empty(), "generic: name is not empty", "empty name");

  // Two objects describe themselves alike: the host may ask either one.
  try {
    std::shared_ptr<Component> again = make();
    std::vector<ParamDesc> params = again->parameters();
    bool same = again->id() == entry.id && again->name() == entry.name && params.size() == entry.parameters.size();
    for (std::size_t i = 0; same && i < params.size(); ++i) same = params[i].name == entry.parameters[i].name;
    report.expect(same, "generic: a second object has the same id, name and parameters",
                  "second object: id '" + again->id() + "', " + std::to_string(params.size()) + " parameters");
  } catch (const std::exception& e) {
    report.fail("generic: a second object has the same id, name and parameters", e.what());
  }

  const std::vector<ParamDesc>& descs = entry.parameters;
  std::set<std::string> seen;
  check_parameters(descs, "parameters: names are non-empty, unique, without spaces or '='", report,
                   [&](const ParamDesc& d) -> std::string {
                     if (d.name.empty()) return "empty name";
                     if (has_space_or_control(d.name) || d.name.find('=') != std::string::npos) return "bad name";
                     if (!seen.insert(d.name).second) return "appears twice";
                     return {};
                   });
  check_parameters(descs, "parameters: default has the parameter's type", report, [](const ParamDesc& d) {
    return type_matches(d) ? std::string() : std::string("the default is not a ") + param_type_name(d.type);
  });
  check_parameters(descs, "parameters: min <= max and the default lies within", report,
                   [](const ParamDesc& d) -> std::string {
                     if (d.type != ParamType::Real && d.type != ParamType::Integer) return {};
                     if (std::isnan(d.min) || std::isnan(d.max) || d.min > d.max) return "min > max or NaN";
                     if (!type_matches(d)) return {};  // reported above
                     try {
                       validate_value(d, d.default_value);
                     } catch (const std::exception& e) {
                       return e.what();
                     }
                     return {};
                   });
  check_parameters(descs, "parameters: a choice lists its choices, the default among them", report,
                   [](const ParamDesc& d) -> std::string {
                     if (d.type != ParamType::Choice) return {};
                     if (d.choices.empty()) return "no choices";
                     auto s = std::get_if<std::string>(&d.default_value);
                     if (!s || std::find(d.choices.begin(), d.choices.end(), *s) == d.choices.end())
                       return "the default is not one of the choices";
                     return {};
                   });
  check_parameters(descs, "parameters: each has help text", report, [](const ParamDesc& d) {
    return d.help.empty() ? std::string("no help text") : std::string();
  });
  check_parameters(descs, "parameters: the default, written as text, parses back", report,
                   [](const ParamDesc& d) -> std::string {
                     if (!type_matches(d)) return {};
                     try {
                       ParamValue back = parse_value(d, format_value(d.default_value));
                       if (format_value(back) != format_value(d.default_value)) return "reads back as " + format_value(back);
                     } catch (const std::exception& e) {
                       return e.what();
                     }
                     return {};
                   });
}

}  // namespace adit::core::conformance
