// The messages shown in the log panel. Thread-safe: the worker thread adds
// lines while the GUI draws them.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace adit::gui {

enum class LogLevel { Info, Warning, Error };

struct LogLine {
  LogLevel level;
  std::string time;  // "12:34:56"
  std::string text;
};

class Log {
 public:
  void info(const std::string& text) { add(LogLevel::Info, text); }
  void warning(const std::string& text) { add(LogLevel::Warning, text); }
  void error(const std::string& text) { add(LogLevel::Error, text); }
  void add(LogLevel level, const std::string& text);
  std::vector<LogLine> lines() const;  // a copy, safe to draw from
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<LogLine> lines_;
};

}  // namespace adit::gui
