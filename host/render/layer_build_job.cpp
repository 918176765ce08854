#include "render/layer_build_job.h"

#include <adit/error.h>

namespace adit::render {

LayerBuildJob::LayerBuildJob(Build build, bool on_thread) : state_(std::make_shared<State>()) {
  state_->progress.touch();
  if (!on_thread) {
    run(*state_, build);
    return;
  }
  thread_ = std::thread([state = state_, build = std::move(build)] { run(*state, build); });
}

LayerBuildJob::~LayerBuildJob() {
  cancel();
  if (!thread_.joinable()) return;
  if (done())
    thread_.join();
  else
    thread_.detach();  // it owns its state; a later return is dropped
}

void LayerBuildJob::run(State& state, const Build& build) {
  try {
    state.outcome = build(state.progress);
  } catch (const Cancelled&) {
    state.outcome = {};
    state.outcome.error = "cancelled";
  } catch (const std::exception& e) {
    state.outcome = {};
    state.outcome.error = e.what();
  } catch (...) {
    state.outcome = {};
    state.outcome.error = "unknown failure";
  }
  state.done.store(true, std::memory_order_release);
}

bool LayerBuildJob::wait_until(std::chrono::steady_clock::time_point deadline) const {
  // Polled: a layer build is waited for a few milliseconds at most.
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return true;
}

LayerBuildOutcome LayerBuildJob::take() {
  if (!done()) throw Error("a layer build's outcome was taken before it was done");
  return std::move(state_->outcome);
}

std::chrono::milliseconds LayerBuildJob::silent_for() const {
  const auto last = std::chrono::steady_clock::time_point(
      std::chrono::steady_clock::duration(state_->progress.last_sign.load()));
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               last);
}

std::chrono::milliseconds LayerBuildJob::running_for() const {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               state_->started);
}

}  // namespace adit::render
