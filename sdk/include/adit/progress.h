// Progress reporting and cancellation for long work (solve, grid
// evaluation, import). The host implements it; plugins call report() now and
// then and check() at safe points.
#pragma once

#include <adit/error.h>
#include <adit/export.h>

#include <string>

namespace adit {

class ADIT_SDK_API Progress {
 public:
  virtual ~Progress() = default;
  // fraction in [0, 1] of the current stage; stage is a short label.
  virtual void report(double fraction, const std::string& stage) = 0;
  virtual bool cancelled() const = 0;
  void check() const {
    if (cancelled()) throw Cancelled();
  }
};

// For callers that need neither reports nor cancellation (tests, tools).
class ADIT_SDK_API SilentProgress final : public Progress {
 public:
  void report(double, const std::string&) override {}
  bool cancelled() const override { return false; }
};

}  // namespace adit
