// Long work (opening a model, importing a file) on a background thread, so
// the window keeps drawing; its progress shows in the log panel, where
// Cancel stops it at the job's next Progress::check(). One job at a time.
// The job must not touch the document: it returns its result to `finish`,
// which runs on the GUI thread (in poll()).
#pragma once

#include <adit/progress.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace adit::gui {

class Log;

class Worker {
 public:
  explicit Worker(Log& log) : log_(log) {}
  ~Worker();  // cancels and joins a running job

  // job runs on the worker thread; finish (may be empty) on the GUI thread
  // after the job succeeded. Errors and cancellation go to the log.
  // Returns false (and starts nothing) while another job runs.
  bool start(const std::string& label, std::function<void(Progress&)> job,
             std::function<void()> finish);
  // On the GUI thread every frame: completes a finished job.
  void poll();
  // Blocks until the current job is done, then polls (screenshot mode).
  void wait();

  bool busy() const { return running_; }
  void cancel() { progress_.cancel = true; }
  const std::string& label() const { return label_; }
  float fraction() const { return progress_.fraction; }
  std::string stage() const;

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

  Log& log_;
  std::thread thread_;
  std::atomic<bool> running_{false}, done_{false};
  WorkerProgress progress_;
  std::string label_, error_;
  bool cancelled_ = false;
  std::function<void()> finish_;
};

}  // namespace adit::gui
