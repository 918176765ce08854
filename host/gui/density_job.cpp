#include "gui/density_job.h"

#include <chrono>

namespace adit::gui {
namespace {

DensityOutcome compute(const DensityRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  DensityOutcome outcome;
  try {
    SilentProgress progress;
    outcome.result =
        core::seismic::event_density(*request.events, request.box, request.options, progress);
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  outcome.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return outcome;
}

}  // namespace

DensityJob::~DensityJob() {
  pending_.reset();
  if (running_.valid()) running_.wait();
}

void DensityJob::start(DensityRequest request) {
  running_ = std::async(std::launch::async, [r = std::move(request)] { return compute(r); });
}

void DensityJob::request(DensityRequest request) {
  if (running_.valid())
    pending_ = std::move(request);
  else
    start(std::move(request));
}

std::optional<DensityOutcome> DensityJob::poll() {
  if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    finished_ = running_.get();
    if (pending_) {
      start(std::move(*pending_));
      pending_.reset();
    }
  }
  std::optional<DensityOutcome> out = std::move(finished_);
  finished_.reset();
  return out;
}

void DensityJob::wait() {
  while (running_.valid()) {
    finished_ = running_.get();
    if (pending_) {
      start(std::move(*pending_));
      pending_.reset();
    }
  }
}

}  // namespace adit::gui
