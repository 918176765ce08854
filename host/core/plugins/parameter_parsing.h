// Parameter values from their descriptions: defaults, "name=value" text (the
// command line's --param, the GUI's text fields) parsed by type and checked
// against range and choices. Every error names the parameter.
#pragma once

#include <adit/parameters.h>

#include <string>
#include <vector>

namespace adit::core {

// "real", "integer", "boolean", "text", "choice", "path".
const char* param_type_name(ParamType type);

// Each description's default value, by name.
ParamValues default_values(const std::vector<ParamDesc>& descs);

// Parses text as a value of the description's type and validates it.
//   Real     "2.5", "1e-3"       Integer  "12"
//   Boolean  true/false/1/0/yes/no/on/off
//   Choice   one of desc.choices Text, Path  as is
// Throws adit::Error: "parameter 'element_size': 'abc' is not a number".
ParamValue parse_value(const ParamDesc& desc, const std::string& text);

// Throws adit::Error when the value has the wrong type for the description,
// is out of [min, max], is not finite, or is not one of the choices.
void validate_value(const ParamDesc& desc, const ParamValue& value);

// The defaults with each "name=value" applied in order. An unknown name is an
// error listing the known ones.
ParamValues values_from_assignments(const std::vector<ParamDesc>& descs,
                                    const std::vector<std::string>& assignments);
// Applies one "name=value" to values.
void apply_assignment(const std::vector<ParamDesc>& descs, ParamValues& values,
                      const std::string& assignment);

// Checks that values hold every described parameter with a valid value and
// nothing else.
void validate_values(const std::vector<ParamDesc>& descs, const ParamValues& values);

// The value as a user would type it: "2.5", "12", "true", "coarse".
std::string format_value(const ParamValue& value);

}  // namespace adit::core
