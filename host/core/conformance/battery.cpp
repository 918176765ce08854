#include "core/conformance/battery.h"

#include <algorithm>

namespace adit::core::conformance {

namespace {

// A function-local static: batteries register during static initialization
// of other files, in an order the language does not fix.
std::vector<Battery>& battery_table() {
  static std::vector<Battery> table;
  return table;
}

}  // namespace

BatteryRegistration::BatteryRegistration(Kind kind, std::string name, BatteryFunction run) {
  battery_table().push_back({kind, std::move(name), run});
}

std::vector<Battery> batteries_for(Kind kind) {
  std::vector<Battery> result;
  for (const Battery& b : battery_table())
    if (b.kind == kind) result.push_back(b);
  std::sort(result.begin(), result.end(), [](const Battery& a, const Battery& b) { return a.name < b.name; });
  return result;
}

}  // namespace adit::core::conformance
