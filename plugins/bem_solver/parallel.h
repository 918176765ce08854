// Runs work(begin, end) over [0, count) on `threads` threads, in chunks of
// fixed bounds taken by whichever thread is free: work must make each
// item's result depend on that item alone (write it by index), so the
// result never depends on timing or the thread count. Workers count
// finished items; the calling thread alone talks to Progress (reports and
// cancellation), so Progress implementations need not be thread-safe.
#pragma once

#include <adit/progress.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

namespace adit::bem {

struct WorkCounter {
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
};

// work(begin, end, counter): process items, add to counter.done, return early
// when counter.stop is set. Throws Cancelled if the user cancelled.
void parallel_chunks(std::size_t count, int threads, Progress& progress, const std::string& stage,
                     const std::function<void(std::size_t, std::size_t, WorkCounter&)>& work);

int resolve_thread_count(long long requested);

}  // namespace adit::bem
