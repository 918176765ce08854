// Reading a conformance Report in tests: one check by name, and every
// failure as text for INFO.
#pragma once

#include "core/conformance/report.h"

#include <string>

namespace adit::core::test {

inline const conformance::CheckResult* find_check(const conformance::Report& report,
                                                  const std::string& check) {
  for (const conformance::CheckResult& r : report.results())
    if (r.check == check) return &r;
  return nullptr;
}

inline std::string failures(const conformance::Report& report) {
  std::string text;
  for (const conformance::CheckResult& r : report.results())
    if (!r.passed) text += r.check + ": " + r.detail + "\n";
  return text;
}

}  // namespace adit::core::test
