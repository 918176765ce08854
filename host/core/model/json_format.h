// Pretty-printing for files people read and edit: objects one key per line,
// lists of numbers on one line ("origin": [0.0, 0.0, 0.0]), a polyline's
// points one per line. Numbers are printed exactly as nlohmann::json does
// (shortest text that reads back to the same double).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace adit::core {

std::string format_json(const nlohmann::ordered_json& value, int indent = 2);

}  // namespace adit::core
