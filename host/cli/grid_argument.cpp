#include "grid_argument.h"

#include "arguments.h"

#include "core/model/grid_text.h"

#include <adit/error.h>

namespace adit::cli {

core::GridSpec parse_grid_argument(const std::string& text, const std::string& name,
                                   bool allow_flat) {
  try {
    return core::parse_grid_box(text, name, allow_flat, "--grid");
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace adit::cli
