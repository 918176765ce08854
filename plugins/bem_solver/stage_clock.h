// Wall and CPU seconds of one stage of a solve. CPU is the whole process's
// (all threads), so on a loaded machine it moves less than wall time.
#pragma once

#include <chrono>
#include <ctime>

namespace adit::bem {

struct StageTime {
  double wall = 0, cpu = 0;  // seconds
};

inline double process_cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

// CPU seconds of the calling thread: parts of a parallel stage, summed over
// the items each thread runs (POSIX clock_gettime, declared by <ctime> here).
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

class StageClock {
 public:
  StageClock() { restart(); }
  void restart() {
    wall0_ = std::chrono::steady_clock::now();
    cpu0_ = process_cpu_seconds();
  }
  StageTime elapsed() const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count(),
            process_cpu_seconds() - cpu0_};
  }
  // elapsed(), then restart(): consecutive stages.
  StageTime lap() {
    const StageTime t = elapsed();
    restart();
    return t;
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ = 0;
};

}  // namespace adit::bem
