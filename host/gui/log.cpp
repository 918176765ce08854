#include "gui/log.h"

#include <ctime>
#include <iostream>

namespace adit::gui {

void Log::add(LogLevel level, const std::string& text) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[16];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &local);
  // Errors also go to stderr, so a failed screenshot run says why.
  if (level == LogLevel::Error) std::cerr << "adit-gui: " << text << "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  lines_.push_back({level, stamp, text});
  if (lines_.size() > 5000) lines_.erase(lines_.begin(), lines_.begin() + 1000);
}

std::vector<LogLine> Log::lines() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lines_;
}

void Log::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  lines_.clear();
}

}  // namespace adit::gui
