#include "core/conformance/report.h"

#include <algorithm>

namespace adit::core::conformance {

void Report::pass(const std::string& check, const std::string& detail) {
  results_.push_back({component_, check, true, detail});
}

void Report::fail(const std::string& check, const std::string& detail) {
  results_.push_back({component_, check, false, detail});
}

bool Report::expect(bool ok, const std::string& check, const std::string& detail) {
  results_.push_back({component_, check, ok, ok ? std::string() : detail});
  return ok;
}

void Report::note(const std::string& text) {
  notes_.push_back(component_.empty() ? text : component_ + ": " + text);
}

int Report::passed() const {
  return static_cast<int>(std::count_if(results_.begin(), results_.end(),
                                        [](const CheckResult& r) { return r.passed; }));
}

int Report::failed() const { return static_cast<int>(results_.size()) - passed(); }

}  // namespace adit::core::conformance
