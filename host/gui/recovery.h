// Crash recovery: while the document has unsaved changes it is written
// every few minutes to state_folder()/recovery.adit, with the path of the
// file it came from beside it (recovery.source). A clean exit or a save
// removes both; finding them at start means the last session ended without
// saving, and the program offers to restore.
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace adit::gui {

class Recovery {
 public:
  explicit Recovery(std::string folder,
                    std::chrono::seconds interval = std::chrono::minutes(3));

  const std::string& model_path() const { return model_path_; }
  // A recovery file left by an earlier session, and its source ("" = new).
  bool found() const;
  std::string source_of_found() const;
  std::string age_of_found() const;  // "5 minutes ago"

  // Time for an autosave (the interval passed since the last one)?
  bool due() const;
  // Call after writing model_path(): records the source and restarts the clock.
  void saved(const std::string& source_path);
  // Removes the recovery files (clean exit, save, discard).
  void discard();

 private:
  std::string folder_, model_path_, source_path_;
  std::chrono::seconds interval_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace adit::gui
