// Temporary folders and file helpers for the registry tests.
#pragma once

#include <string>

namespace adit::test {

// A fresh empty folder under the system temporary folder, removed with it.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::string fixture(const std::string& file_name);  // a fixture plugin's path
bool exists(const std::string& path);
void copy_file(const std::string& from, const std::string& to);
void write_text(const std::string& path, const std::string& text);
// True when the file is mapped into this process (/proc/self/maps).
bool is_mapped(const std::string& path);

}  // namespace adit::test
