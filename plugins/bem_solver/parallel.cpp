#include "parallel.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace adit::bem {

int resolve_thread_count(long long requested) {
  if (requested > 0) return static_cast<int>(std::min<long long>(requested, 256));
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallel_chunks(std::size_t count, int threads, Progress& progress, const std::string& stage,
                     const std::function<void(std::size_t, std::size_t, WorkCounter&)>& work) {
  WorkCounter counter;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const std::size_t n_threads = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
  // Chunks handed out as threads free up balance work whose cost varies
  // along the range (far blocks of very different sizes); each item's
  // result depends on the item alone, so the order taken does not matter.
  const std::size_t chunk = std::max<std::size_t>(1, std::min<std::size_t>(64, count / (16 * n_threads) + 1));
  std::atomic<std::size_t> next{0};
  auto run = [&](std::size_t) {
    try {
      while (!counter.stop) {
        const std::size_t begin = next.fetch_add(chunk);
        if (begin >= count) break;
        work(begin, std::min(count, begin + chunk), counter);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      counter.stop = true;
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(run, t);
  progress.report(0.0, stage);
  bool cancelled = false;
  if (n_threads == 1) {
    // Single thread: process in chunks and poll between them.
    for (std::size_t begin = 0; begin < count && !counter.stop; begin += chunk) {
      try {
        work(begin, std::min(count, begin + chunk), counter);
      } catch (...) {
        failure = std::current_exception();
        break;
      }
      progress.report(static_cast<double>(counter.done) / count, stage);
      if (progress.cancelled()) {
        cancelled = true;
        break;
      }
    }
  } else {
    std::thread main_worker(run, 0);
    while (counter.done < count && !counter.stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      progress.report(static_cast<double>(counter.done) / count, stage);
      if (progress.cancelled()) {
        cancelled = true;
        counter.stop = true;
      }
    }
    main_worker.join();
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (cancelled) throw Cancelled();
  progress.report(1.0, stage);
}

}  // namespace adit::bem
