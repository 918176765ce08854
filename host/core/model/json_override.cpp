#include "core/model/json_override.h"

#include <adit/error.h>

#include <cctype>
#include <variant>

namespace adit::core {
namespace {

using Segment = std::variant<std::string, std::size_t>;  // key or [index]

std::vector<Segment> parse_path(const std::string& path, const std::string& assignment) {
  auto fail = [&](const std::string& why) {
    throw Error("--set " + assignment + ": " + why);
  };
  std::vector<Segment> segments;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      std::size_t close = path.find(']', i);
      if (close == std::string::npos) fail("missing ']'");
      std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9) fail("bad index [" + digits + "]");
      for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) fail("bad index [" + digits + "]");
      segments.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) fail("key path ends with '.'");
      }
    } else {
      std::size_t end = path.find_first_of(".[", i);
      if (end == std::string::npos) end = path.size();
      if (end == i) fail("empty key in '" + path + "'");
      segments.emplace_back(path.substr(i, end - i));
      i = end;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) fail("key path ends with '.'");
      }
    }
  }
  if (segments.empty()) fail("empty key");
  return segments;
}

std::string describe(const std::vector<Segment>& segments, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    if (auto key = std::get_if<std::string>(&segments[i]))
      out += (out.empty() ? "" : ".") + *key;
    else
      out += "[" + std::to_string(std::get<std::size_t>(segments[i])) + "]";
  }
  return out.empty() ? std::string("the model") : out;
}

template <class Json>
Json parse_value(const std::string& text) {
  // JSON when it parses (numbers, booleans, arrays, quoted strings), so
  // "--set material.E=5e4" sets a number; anything else is a string.
  Json value = Json::parse(text, nullptr, false);
  if (value.is_discarded()) return Json(text);
  return value;
}

template <class Json>
void apply_override_to(Json& document, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw Error("--set " + assignment + ": expected key=value");
  const std::vector<Segment> segments = parse_path(assignment.substr(0, eq), assignment);
  const Json value = parse_value<Json>(assignment.substr(eq + 1));

  Json* node = &document;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (auto key = std::get_if<std::string>(&segments[i])) {
      if (node->is_null()) *node = Json::object();
      if (!node->is_object())
        throw Error("--set " + assignment + ": " + describe(segments, i) + " is not an object");
      node = &(*node)[*key];
    } else {
      const std::size_t index = std::get<std::size_t>(segments[i]);
      if (!node->is_array())
        throw Error("--set " + assignment + ": " + describe(segments, i) + " is not a list");
      if (index >= node->size())
        throw Error("--set " + assignment + ": " + describe(segments, i + 1) +
                    " does not exist (the list has " + std::to_string(node->size()) +
                    " entries)");
      node = &(*node)[index];
    }
  }
  *node = value;
}

}  // namespace

void apply_override(nlohmann::json& document, const std::string& assignment) {
  apply_override_to(document, assignment);
}
void apply_override(nlohmann::ordered_json& document, const std::string& assignment) {
  apply_override_to(document, assignment);
}
void apply_overrides(nlohmann::json& document, const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) apply_override_to(document, a);
}
void apply_overrides(nlohmann::ordered_json& document,
                     const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) apply_override_to(document, a);
}

}  // namespace adit::core
