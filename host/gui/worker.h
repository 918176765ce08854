// Long work (opening a model, importing a file, the analysis) on a
// background thread, so the window keeps drawing; its progress shows in the
// log panel, where Cancel stops it at the job's next Progress::check(). One
// job at a time. The job must not touch the document: it returns its result
// to `finish`, which runs on the GUI thread (in poll()).
//
// A job that does not stop within 1 s of Cancel (a plugin that hangs, or
// never checks) is abandoned: it is reported as not responding, naming what
// blame() says is running, the program gets control back, and the thread is
// left to itself; whatever it returns later is dropped. Its state is its own
// (JobState), so the next job cannot be disturbed by it.
#pragma once

#include <adit/progress.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace adit::gui {

class Log;

class Worker {
 public:
  explicit Worker(Log& log) : log_(log) {}
  // Cancels and joins a running job; one that does not stop within the
  // grace period is abandoned too, and ends with the process.
  ~Worker();

  // job runs on the worker thread; finish (may be empty) on the GUI thread
  // after the job succeeded. Errors and cancellation go to the log. Cancel
  // pressed before finish runs discards the result even when the job had
  // already returned: what the user sees never depends on that race.
  // Returns false (and starts nothing) while another job runs.
  bool start(const std::string& label, std::function<void(Progress&)> job,
             std::function<void()> finish);
  // On the GUI thread every frame: completes a finished job, or abandons
  // one that ignored Cancel for longer than the grace period.
  void poll();
  // Blocks until the current job is done (or abandoned), then polls
  // (screenshot mode).
  void wait();

  bool busy() const { return static_cast<bool>(job_); }
  void cancel();
  const std::string& label() const { return label_; }
  float fraction() const { return job_ ? job_->progress.fraction.load() : 0.0f; }
  std::string stage() const;

  // What is running when a job does not respond ("plugin 'x' (path) in
  // evaluate"), for the log; empty when unknown.
  void set_blame(std::function<std::string()> blame) { blame_ = std::move(blame); }
  // How long a cancelled job may take to return before it is abandoned.
  void set_grace(std::chrono::milliseconds grace) { grace_ = grace; }
  // Jobs abandoned so far (their threads may still run).
  int abandoned() const { return abandoned_; }

 private:
  class WorkerProgress final : public Progress {
   public:
    void report(double fraction, const std::string& stage) override;
    bool cancelled() const override { return cancel; }
    std::atomic<float> fraction{0.0f};
    std::atomic<bool> cancel{false};
    mutable std::mutex mutex;
    std::string stage;
  };
  // Shared by the GUI thread and the job's thread, which keeps it alive.
  struct JobState {
    WorkerProgress progress;
    std::string error;
    bool cancelled = false;
    std::atomic<bool> done{false};
  };
  void abandon();

  Log& log_;
  std::thread thread_;
  std::shared_ptr<JobState> job_;  // null when idle
  std::string label_;
  std::function<void()> finish_;
  std::function<std::string()> blame_;
  std::chrono::milliseconds grace_{1000};
  std::optional<std::chrono::steady_clock::time_point> cancelled_at_;
  int abandoned_ = 0;
};

}  // namespace adit::gui
