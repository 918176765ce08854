// A grid's file name in a results folder: letters, digits, '-' and '_' kept,
// anything else '_'; "gridN" (N from 1) for an empty name.
#pragma once

#include <cctype>
#include <cstddef>
#include <string>

namespace adit::core {

inline std::string result_file_name(const std::string& name, std::size_t index) {
  std::string out;
  for (char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "grid" + std::to_string(index + 1) : out;
}

}  // namespace adit::core
