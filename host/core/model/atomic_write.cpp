#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <cerrno>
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

std::string temporary_name(const std::filesystem::path& target) {
  std::random_device device;
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".%08x.tmp", static_cast<unsigned>(device()));
  std::filesystem::path tmp = target;
  tmp.replace_filename("." + target.filename().string() + suffix);
  return tmp.string();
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
