#include "core/analysis/analysis_timing.h"

#include <cstdio>

namespace adit::core {

void AnalysisTiming::add(const std::string& name, double seconds) {
  claimed_ += seconds;
  for (TimedPart& part : parts_)
    if (part.name == name) {
      part.seconds += seconds;
      return;
    }
  parts_.push_back({name, seconds});
}

TimingSummary AnalysisTiming::summary() const {
  TimingSummary s;
  s.total_seconds = elapsed();
  s.parts = parts_;
  // Below a microsecond is rounding, not a part of the wait.
  if (const double other = s.total_seconds - claimed_; other > 1e-6)
    s.parts.push_back({"other", other});
  return s;
}

std::string TimingSummary::text() const {
  auto seconds = [](double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f s", s);
    return std::string(buffer);
  };
  std::string text = seconds(total_seconds) + " in all";
  for (std::size_t n = 0; n < parts.size(); ++n)
    text += (n == 0 ? ": " : ", ") + parts[n].name + " " + seconds(parts[n].seconds);
  return text;
}

}  // namespace adit::core
