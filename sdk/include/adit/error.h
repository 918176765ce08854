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

// Thrown when work would need more memory than the machine has (or than a
// memory_limit parameter allows): the message gives the estimate, what is
// available and what to change. The command line exits with its own code
// for it (3), since the input itself is valid.
class ADIT_SDK_API NotEnoughMemory : public Error {
 public:
  explicit NotEnoughMemory(const std::string& message) : Error(message) {}
};

}  // namespace adit
