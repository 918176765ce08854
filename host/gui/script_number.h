// A number in a script line: the whole word, finite, or an adit::Error
// naming it (the runner adds the file and line).
#pragma once

#include <adit/error.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace adit::gui {

inline double script_number(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value)) throw Error("'" + text + "' is not a number");
  return value;
}

}  // namespace adit::gui
