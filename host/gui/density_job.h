// Event or energy density recomputed off the GUI thread while the time
// window or magnitude range moves: one computation at a time, and of the
// requests made meanwhile only the newest runs next (a slider that moves
// for a second starts two or three, not sixty).
#pragma once

#include "core/seismic/event_density.h"

#include <adit/grid.h>

#include <future>
#include <memory>
#include <optional>
#include <string>

namespace adit::gui {

struct DensityRequest {
  std::shared_ptr<const PointSet> events;
  core::GridSpec box;
  core::seismic::DensityOptions options;
};

struct DensityOutcome {
  core::seismic::DensityResult result;
  std::string error;  // empty when it worked
  double milliseconds = 0;
};

class DensityJob {
 public:
  DensityJob() = default;
  ~DensityJob();
  DensityJob(const DensityJob&) = delete;
  DensityJob& operator=(const DensityJob&) = delete;

  // Starts now when idle, else replaces the request waiting for the running one.
  void request(DensityRequest request);
  // Once a frame: the result finished since the last call (the next waiting
  // request starts then), or nothing.
  std::optional<DensityOutcome> poll();
  // Blocks until the running and the waiting request are done; their last
  // result comes from the next poll (scripted runs).
  void wait();
  bool busy() const { return running_.valid() || pending_.has_value(); }

 private:
  void start(DensityRequest request);
  std::future<DensityOutcome> running_;
  std::optional<DensityRequest> pending_;
  std::optional<DensityOutcome> finished_;
};

}  // namespace adit::gui
