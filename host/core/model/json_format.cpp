#include "core/model/json_format.h"

#include <adit/error.h>

namespace adit::core {
namespace {

// A model file is UTF-8 JSON. Text that is not (a file name with other
// bytes) cannot be saved faithfully: say which value, instead of
// nlohmann's bare "invalid UTF-8 byte".
std::string scalar_text(const nlohmann::ordered_json& value, const std::string& where) {
  try {
    return value.dump();
  } catch (const nlohmann::ordered_json::type_error&) {
    throw Error(where + " holds text that is not UTF-8 (" + value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) +
                "): a model file keeps UTF-8 only; rename the file or folder");
  }
}

bool is_scalar_list(const nlohmann::ordered_json& value) {
  if (!value.is_array()) return false;
  for (const auto& element : value)
    if (element.is_structured()) return false;
  return true;
}

void write(const nlohmann::ordered_json& value, int indent, int depth, const std::string& where, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string closing_pad(static_cast<std::size_t>(indent * depth), ' ');
  if (value.is_object() && !value.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      const std::string key_path = where.empty() ? it.key() : where + "." + it.key();
      out += pad + scalar_text(nlohmann::ordered_json(it.key()), key_path) + ": ";
      write(it.value(), indent, depth + 1, key_path, out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += closing_pad + "}";
  } else if (value.is_array() && !value.empty() && !is_scalar_list(value)) {
    out += "[\n";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += pad;
      write(value[i], indent, depth + 1, where + "[" + std::to_string(i) + "]", out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += closing_pad + "]";
  } else if (value.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < value.size(); ++i)
      out += (i ? ", " : "") + scalar_text(value[i], where + "[" + std::to_string(i) + "]");
    out += "]";
  } else {
    out += scalar_text(value, where.empty() ? "the model" : where);  // scalars, {} and []
  }
}

}  // namespace

std::string format_json(const nlohmann::ordered_json& value, int indent) {
  std::string out;
  write(value, indent, 0, "", out);
  return out + "\n";
}

}  // namespace adit::core
