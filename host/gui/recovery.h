// Crash recovery. While the document has unsaved changes, each session
// writes it every `interval` to a file of its own in the state folder
// (recovery-<session>.adit, with the path of the model it came from in
// recovery-<session>.source beside it). A save or a clean exit removes that
// session's files only. Files of other sessions found later were left by a
// session that did not end cleanly: they are offered when their model is
// opened (or, at a plain start, the newest of any model), and removed only
// when the user restores them and the work is safe again, or declines them.
// Unattended runs neither offer nor remove them.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

// Recovery data another session left behind.
struct RecoveredWork {
  std::string model_path;   // the autosaved model (.adit)
  std::string source_path;  // its ".source" marker
  std::string source;       // the model file it was edited from ("" = never saved)
  std::filesystem::file_time_type written;
};

class Recovery {
 public:
  explicit Recovery(std::string folder, std::chrono::seconds interval = std::chrono::minutes(3));

  // This session's autosave file.
  const std::string& model_path() const { return model_path_; }
  std::chrono::seconds interval() const { return interval_; }

  // Time for an autosave (the interval passed since the last one)?
  bool due() const;
  // Call after writing model_path(): records the source and restarts the clock.
  void saved(const std::string& source_path);
  // Removes this session's own files (clean exit, save); never another's.
  void discard();

  // Work other sessions left, newest first (an older Adit's single
  // recovery.adit included).
  std::vector<RecoveredWork> left_behind() const;
  // The newest left for the model at source (compared as absolute paths).
  std::optional<RecoveredWork> left_for(const std::string& source) const;
  std::optional<RecoveredWork> newest_left() const;
  // Removes work that was offered and declined, or restored and safe again.
  static void remove(const RecoveredWork& work);
  static std::string age(const RecoveredWork& work);  // "5 minutes ago"

 private:
  std::string folder_, model_path_, source_path_;
  std::chrono::seconds interval_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace adit::gui
