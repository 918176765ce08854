#include "core/io/finite_values.h"

#include <adit/error.h>

#include <cmath>

namespace adit::core {

void require_finite(const std::vector<double>& values, std::size_t components, const std::string& what,
                    const std::string& item) {
  for (std::size_t n = 0; n < values.size(); ++n)
    if (!std::isfinite(values[n]))
      throw Error(what + " is " + (std::isnan(values[n]) ? "NaN" : "infinite") + " at " + item + " " +
                  std::to_string(n / components) +
                  (components > 1 ? " (component " + std::to_string(n % components) + ")" : std::string()));
}

void require_finite(const Field& field, const std::string& item) {
  require_finite(field.values, field.components(), "field '" + field.name + "'", item);
}

}  // namespace adit::core
