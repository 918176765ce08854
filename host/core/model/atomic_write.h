// Saving without ever leaving a half-written file: write a temporary file in
// the same folder, fsync it, rename it over the target, fsync the folder.
// Generic over bytes so every saver (models, results, autosave) reuses it.
#pragma once

#include <functional>
#include <string>

namespace adit::core {

// Throws adit::Error naming the path when any step fails; the old file (if
// any) is then untouched and the temporary file removed.
void atomic_write(const std::string& path, const std::string& bytes);

// For tests: called after the temporary file is written and synced, just
// before the rename. Throwing from it simulates a failure at that point.
void atomic_write(const std::string& path, const std::string& bytes,
                  const std::function<void()>& before_rename);

}  // namespace adit::core
