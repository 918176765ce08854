// How long an analysis made the user wait, and on what: the whole wait from
// the moment a command or the desktop program started it, and its parts
// (loading, mesh check, solve, wall stresses, grids, strength factor,
// writing...), which add up to the whole: what no part claimed is "other".
//
//   AnalysisTiming timing;                       // the clock starts
//   timing.time("mesh check", [&] { ... });      // a part, also if it throws
//   const TimingSummary s = timing.summary();    // total and parts, at once
//   std::cout << s.text() << "\n";  // "4.52 s in all: loading 0.31 s, ..."
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace adit::core {

struct TimedPart {
  std::string name;
  double seconds = 0;
};

struct TimingSummary {
  double total_seconds = 0;
  std::vector<TimedPart> parts;  // sum to total_seconds (to rounding)
  // "4.52 s in all: loading 0.31 s, mesh check 0.02 s, ..." (2 decimals).
  std::string text() const;
};

class AnalysisTiming {
 public:
  using Clock = std::chrono::steady_clock;

  AnalysisTiming() : start_(Clock::now()) {}

  // Runs f and adds its wall time to the part `name` (made, in order of
  // first use, when new). Time that parts timed inside f claim is theirs,
  // not this part's, so nothing counts twice.
  template <class F>
  decltype(auto) time(const std::string& name, F&& f) {
    const Clock::time_point begin = Clock::now();
    const double claimed_before = claimed_;
    struct Finish {
      AnalysisTiming& timing;
      const std::string& name;
      Clock::time_point begin;
      double claimed_before;
      ~Finish() {
        const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
        const double inner = timing.claimed_ - claimed_before;
        timing.add(name, elapsed - inner);
      }
    } finish{*this, name, begin, claimed_before};
    return std::forward<F>(f)();
  }

  // Adds seconds to the part `name`.
  void add(const std::string& name, double seconds);
  // Seconds since the clock started.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // The total now and the parts, with "other" last when the parts leave
  // time unclaimed.
  TimingSummary summary() const;

  // A command that reported the summary itself (with what it wrote) marks
  // it, so its caller does not report a second one.
  void mark_reported() { reported_ = true; }
  bool reported() const { return reported_; }

 private:
  Clock::time_point start_;
  std::vector<TimedPart> parts_;
  double claimed_ = 0;  // seconds of all parts so far
  bool reported_ = false;
};

}  // namespace adit::core
