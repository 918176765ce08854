#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace adit::core {
namespace {

std::string system_error(const std::string& what, const std::string& path) {
  return "cannot save " + path + ": " + what + ": " + std::strerror(errno);
}

// Closes the descriptor and removes the temporary file unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path) : path_(std::move(path)) {}
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  int& fd() { return fd_; }
  const std::string& path() const { return path_; }
  void release() { released_ = true; }

 private:
  std::string path_;
  int fd_ = -1;
  bool released_ = false;
};

// ".NAME.<pid>-<random>.tmp": the writer's process id tells a temporary
// file being written now from one a killed writer left behind.
std::string temporary_name(const std::filesystem::path& target) {
  std::random_device device;
  char suffix[48];
  std::snprintf(suffix, sizeof suffix, ".%ld-%08x.tmp", static_cast<long>(::getpid()),
                static_cast<unsigned>(device()));
  std::filesystem::path tmp = target;
  tmp.replace_filename("." + target.filename().string() + suffix);
  return tmp.string();
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Removes temporary files of target that writers killed mid-save left (their
// process is gone; files of the older ".NAME.<random>.tmp" form once they
// are a minute old). Best effort: a failure here never fails the save.
void remove_stale_temporaries(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const std::string prefix = "." + target.filename().string() + ".";
  fs::path folder = target.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + 4 || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - 4, 4, ".tmp") != 0)
      continue;
    const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    const std::size_t dash = middle.find('-');
    bool stale = false;
    if (dash != std::string::npos) {
      char* end_of_pid = nullptr;
      const long pid = std::strtol(middle.c_str(), &end_of_pid, 10);
      stale = end_of_pid == middle.c_str() + dash && !process_alive(pid);
    } else {
      std::error_code time_error;
      const auto written = fs::last_write_time(it->path(), time_error);
      stale = !time_error && fs::file_time_type::clock::now() - written > std::chrono::minutes(1);
    }
    std::error_code remove_error;
    if (stale) fs::remove(it->path(), remove_error);
  }
}

void write_all(int fd, const std::string& bytes, const std::string& target) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(system_error("write failed", target));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void atomic_write(const std::string& path, const std::string& bytes) {
  atomic_write(path, bytes, {});
}

void atomic_write(const std::string& path, const std::string& bytes,
                  const std::function<void()>& before_rename) {
  const std::filesystem::path target(path);
  std::filesystem::path folder = target.parent_path();
  if (folder.empty()) folder = ".";

  remove_stale_temporaries(target);
  TemporaryFile tmp(temporary_name(target));
  tmp.fd() = ::open(tmp.path().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (tmp.fd() < 0) throw Error(system_error("cannot create a file in " + folder.string(), path));
  // Keep the permissions of the file being replaced.
  struct stat existing;
  if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
    ::fchmod(tmp.fd(), existing.st_mode & 07777);
  write_all(tmp.fd(), bytes, path);
  if (::fsync(tmp.fd()) != 0) throw Error(system_error("fsync failed", path));
  if (::close(tmp.fd()) != 0) {
    tmp.fd() = -1;
    throw Error(system_error("close failed", path));
  }
  tmp.fd() = -1;

  if (before_rename) before_rename();
  if (std::rename(tmp.path().c_str(), path.c_str()) != 0)
    throw Error(system_error("rename failed", path));
  tmp.release();

  // The rename is durable only once the folder entry is on disk.
  int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) throw Error(system_error("cannot open folder " + folder.string(), path));
  const int synced = ::fsync(dir);
  ::close(dir);
  if (synced != 0) throw Error(system_error("fsync of folder failed", path));
}

}  // namespace adit::core
