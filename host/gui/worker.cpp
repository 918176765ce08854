#include "gui/worker.h"

#include "gui/log.h"

#include <adit/error.h>

#include <chrono>

namespace adit::gui {

void Worker::WorkerProgress::report(double value, const std::string& text) {
  fraction = static_cast<float>(value);
  std::lock_guard<std::mutex> lock(mutex);
  stage = text;
}

std::string Worker::stage() const {
  std::lock_guard<std::mutex> lock(progress_.mutex);
  return progress_.stage;
}

Worker::~Worker() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

bool Worker::start(const std::string& label, std::function<void(Progress&)> job,
                   std::function<void()> finish) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  label_ = label;
  error_.clear();
  cancelled_ = false;
  finish_ = std::move(finish);
  progress_.fraction = 0.0f;
  progress_.cancel = false;
  progress_.report(0.0, label);
  running_ = true;
  done_ = false;
  thread_ = std::thread([this, job = std::move(job)] {
    try {
      job(progress_);
    } catch (const Cancelled&) {
      cancelled_ = true;
    } catch (const std::exception& e) {
      error_ = e.what();
    } catch (...) {
      error_ = "unknown failure";
    }
    done_ = true;
  });
  return true;
}

void Worker::poll() {
  if (!running_ || !done_) return;
  thread_.join();
  running_ = false;
  if (cancelled_) {
    log_.warning(label_ + ": cancelled");
  } else if (!error_.empty()) {
    log_.error(label_ + ": " + error_);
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
  while (running_ && !done_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  poll();
}

}  // namespace adit::gui
