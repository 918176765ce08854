// A results folder written as a unit. Every file goes first into a staging
// folder inside the target (same file system, so moving is a rename);
// cancellation is honoured between files. commit() removes the old
// summary, moves each staged file over its old version and writes the
// summary last, atomically: it marks a complete set. A set destroyed without
// commit (an error, Ctrl+C) removes its staging folder and leaves the old
// results as they were; staging folders left by killed runs are removed by
// the next run.
//
//   ResultSet set(out_dir, progress);
//   write_vtu(set.stage("walls.vtu"), walls);       // throws Cancelled on Ctrl+C
//   set.commit("summary.json", summary_text);
#pragma once

#include <adit/progress.h>

#include <filesystem>
#include <string>
#include <vector>

namespace adit::core {

class ResultSet {
 public:
  // Creates `folder` (if needed) and the staging folder; removes stale ones.
  ResultSet(std::filesystem::path folder, const Progress& progress);
  ~ResultSet();
  ResultSet(const ResultSet&) = delete;
  ResultSet& operator=(const ResultSet&) = delete;

  // Where to write `leaf` (a plain file name); throws Cancelled first when
  // the user has asked to stop.
  std::string stage(const std::string& leaf);
  // The staged files in the order staged.
  const std::vector<std::string>& leaves() const { return leaves_; }
  // Moves every staged file into the folder, then writes the summary.
  // Throws adit::Error naming the file when a move fails (the summary is
  // then absent, so the set is not taken for complete).
  void commit(const std::string& summary_leaf, const std::string& summary_bytes);

  // Staging folders are named with this prefix, the process id and a random part.
  static constexpr const char* kStagingPrefix = ".adit-staging-";

 private:
  std::filesystem::path folder_, staging_;
  const Progress& progress_;
  std::vector<std::string> leaves_;
  bool created_folder_ = false, committed_ = false;
};

}  // namespace adit::core
