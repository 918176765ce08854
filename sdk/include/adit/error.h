// The one error type plugins throw: its message is shown to the user as is,
// so it names the file, line, entity or parameter at fault.
#pragma once

#include <adit/export.h>

#include <stdexcept>
#include <string>

namespace adit {

class ADIT_SDK_API Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Thrown by Progress::check() when the user cancelled the work.
class ADIT_SDK_API Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled by the user") {}
};

}  // namespace adit
