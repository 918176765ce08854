#include "core/model/json_format.h"

namespace adit::core {
namespace {

bool is_scalar_list(const nlohmann::ordered_json& value) {
  if (!value.is_array()) return false;
  for (const auto& element : value)
    if (element.is_structured()) return false;
  return true;
}

void write(const nlohmann::ordered_json& value, int indent, int depth, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string closing_pad(static_cast<std::size_t>(indent * depth), ' ');
  if (value.is_object() && !value.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      out += pad + nlohmann::ordered_json(it.key()).dump() + ": ";
      write(it.value(), indent, depth + 1, out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += closing_pad + "}";
  } else if (value.is_array() && !value.empty() && !is_scalar_list(value)) {
    out += "[\n";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += pad;
      write(value[i], indent, depth + 1, out);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += closing_pad + "]";
  } else if (value.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + value[i].dump();
    out += "]";
  } else {
    out += value.dump();  // scalars, {} and []
  }
}

}  // namespace

std::string format_json(const nlohmann::ordered_json& value, int indent) {
  std::string out;
  write(value, indent, 0, out);
  return out + "\n";
}

}  // namespace adit::core
