#include "core/io/result_set.h"

#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <random>
#include <string>
#include <system_error>

namespace adit::core {
namespace {

namespace fs = std::filesystem;

// The pid in ".adit-staging-<pid>-<random>", or 0 when the name has none.
long staging_pid(const std::string& name) {
  const std::string prefix = ResultSet::kStagingPrefix;
  if (name.rfind(prefix, 0) != 0) return 0;
  try {
    return std::stol(name.substr(prefix.size()));
  } catch (const std::exception&) {
    return 0;
  }
}

// Staging folders of runs that are no longer alive (killed while writing).
void remove_stale_staging(const fs::path& folder) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const long pid = staging_pid(entry.path().filename().string());
    if (pid > 0 && pid != long(getpid()) && kill(pid_t(pid), 0) != 0 && errno == ESRCH)
      fs::remove_all(entry.path(), error);
  }
}

}  // namespace

ResultSet::ResultSet(fs::path folder, const Progress& progress)
    : folder_(std::move(folder)), progress_(progress) {
  std::error_code error;
  created_folder_ = !fs::exists(folder_, error);
  fs::create_directories(folder_, error);
  if (!fs::is_directory(folder_))
    throw Error(folder_.string() + ": cannot create the results folder (" + error.message() + ")");
  remove_stale_staging(folder_);
  std::random_device random;
  staging_ = folder_ / (std::string(kStagingPrefix) + std::to_string(getpid()) + "-" +
                        std::to_string(random()));
  if (!fs::create_directory(staging_, error))
    throw Error(staging_.string() + ": cannot create a staging folder (" + error.message() + ")");
}

ResultSet::~ResultSet() {
  std::error_code error;
  fs::remove_all(staging_, error);
  // A folder made for a set that was never committed goes again (if empty).
  if (created_folder_ && !committed_) fs::remove(folder_, error);
}

std::string ResultSet::stage(const std::string& leaf) {
  progress_.check();
  leaves_.push_back(leaf);
  return (staging_ / leaf).string();
}

void ResultSet::commit(const std::string& summary_leaf, const std::string& summary_bytes) {
  progress_.check();  // the last moment a Ctrl+C leaves the old set whole
  std::error_code error;
  fs::remove(folder_ / summary_leaf, error);
  for (const std::string& leaf : leaves_) {
    fs::rename(staging_ / leaf, folder_ / leaf, error);
    if (error)
      throw Error((folder_ / leaf).string() + ": cannot replace it with the new result (" +
                  error.message() + ")");
  }
  committed_ = true;  // files have moved in: the folder is no longer ours to remove
  atomic_write((folder_ / summary_leaf).string(), summary_bytes);
}

}  // namespace adit::core
