// One visual layer's build, run on a thread of its own (the desktop
// program) or at once (the command line), so a visualizer that hangs cannot
// stop the caller. The job's state is shared with its thread: a job given
// up on (its handle destroyed while it runs) keeps what its build holds,
// the plugin objects that keep their library loaded, until it returns, if
// ever, and whatever it returns then is dropped.
//
//   LayerBuildJob job([&](Progress& p) { return outcome_of(p); }, true);
//   if (job.done()) use(job.take());
//   else if (job.silent_for() > 3s) show("not responding");
#pragma once

#include <adit/progress.h>
#include <adit/render_geometry.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>

namespace adit::render {

// What a build gave.
struct LayerBuildOutcome {
  RenderGeometry geometry;  // over the layer's own range
  // Its range parameters are automatic, so it may be built again over its
  // field's range in the scene (visual_layers.h).
  bool follows_shared_range = false;
  // Built again over `shared_range` when that was asked for and wider.
  std::optional<RenderGeometry> shared;
  std::optional<std::pair<float, float>> shared_range;
  std::string error;         // the layer failed: nothing of it is drawn
  std::string shared_error;  // the second build failed: the first is drawn
};

class LayerBuildJob {
 public:
  using Build = std::function<LayerBuildOutcome(Progress&)>;
  // on_thread false: build runs before the constructor returns. An
  // exception from build becomes the outcome's error.
  LayerBuildJob(Build build, bool on_thread);
  // Cancels; a thread still running is left to itself.
  ~LayerBuildJob();
  LayerBuildJob(const LayerBuildJob&) = delete;
  LayerBuildJob& operator=(const LayerBuildJob&) = delete;

  bool done() const { return state_->done.load(std::memory_order_acquire); }
  // Waits at most until `deadline` for the build; true when it is done.
  bool wait_until(std::chrono::steady_clock::time_point deadline) const;
  // The outcome, once done (moved out: call once).
  LayerBuildOutcome take();
  // Since the build last reported progress or asked whether it is
  // cancelled (or since it started): a plugin doing neither for long is
  // not responding.
  std::chrono::milliseconds silent_for() const;
  std::chrono::milliseconds running_for() const;
  // Asks the build to stop at its next Progress::check().
  void cancel() { state_->progress.cancel.store(true); }

 private:
  class JobProgress final : public Progress {
   public:
    void report(double, const std::string&) override { touch(); }
    bool cancelled() const override {
      touch();
      return cancel.load();
    }
    void touch() const {
      last_sign.store(std::chrono::steady_clock::now().time_since_epoch().count());
    }
    std::atomic<bool> cancel{false};
    mutable std::atomic<std::chrono::steady_clock::rep> last_sign{0};
  };
  struct State {
    JobProgress progress;
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
    LayerBuildOutcome outcome;
    std::atomic<bool> done{false};
  };
  static void run(State& state, const Build& build);

  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace adit::render
