#include "gui/worker.h"

#include "gui/log.h"

#include <adit/error.h>

namespace adit::gui {

void Worker::WorkerProgress::report(double value, const std::string& text) {
  fraction = static_cast<float>(value);
  std::lock_guard<std::mutex> lock(mutex);
  stage = text;
}

std::string Worker::stage() const {
  if (!job_) return {};
  std::lock_guard<std::mutex> lock(job_->progress.mutex);
  return job_->progress.stage;
}

Worker::~Worker() {
  cancel();
  const auto give_up = std::chrono::steady_clock::now() + grace_;
  while (job_ && !job_->done && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // One that still runs is left to end with the process: the objects it
  // calls hold their plugin library loaded themselves (guarded_object.h).
  if (job_ && !job_->done) abandon();
  if (thread_.joinable()) thread_.join();
}

bool Worker::start(const std::string& label, std::function<void(Progress&)> job,
                   std::function<void()> finish) {
  if (job_) return false;
  if (thread_.joinable()) thread_.join();
  label_ = label;
  finish_ = std::move(finish);
  cancelled_at_.reset();
  job_ = std::make_shared<JobState>();
  job_->progress.report(0.0, label);
  thread_ = std::thread([state = job_, job = std::move(job)] {
    try {
      job(state->progress);
    } catch (const Cancelled&) {
      state->cancelled = true;
    } catch (const std::exception& e) {
      state->error = e.what();
    } catch (...) {
      state->error = "unknown failure";
    }
    state->done = true;
  });
  return true;
}

void Worker::cancel() {
  if (!job_) return;
  job_->progress.cancel = true;
  if (!cancelled_at_) cancelled_at_ = std::chrono::steady_clock::now();
}

void Worker::abandon() {
  const std::string running = blame_ ? blame_() : std::string();
  log_.error(label_ + ": not responding " + std::to_string(grace_.count()) + " ms after Cancel" +
             (running.empty() ? std::string() : "; " + running + " did not return") +
             ". Its work is abandoned (it may keep a processor busy until Adit quits).");
  thread_.detach();
  job_.reset();
  finish_ = nullptr;
  ++abandoned_;
}

void Worker::poll() {
  if (!job_) return;
  if (!job_->done) {
    if (cancelled_at_ && std::chrono::steady_clock::now() - *cancelled_at_ >= grace_) abandon();
    return;
  }
  thread_.join();
  const std::shared_ptr<JobState> state = std::move(job_);
  if (state->cancelled || state->progress.cancel) {
    log_.warning(label_ + ": cancelled");
  } else if (!state->error.empty()) {
    log_.error(label_ + ": " + state->error);
  } else if (finish_) {
    try {
      finish_();
    } catch (const std::exception& e) {
      log_.error(label_ + ": " + e.what());
    }
  }
  finish_ = nullptr;
}

void Worker::wait() {
  while (job_ && !job_->done) {
    if (cancelled_at_ && std::chrono::steady_clock::now() - *cancelled_at_ >= grace_) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  poll();
}

}  // namespace adit::gui
