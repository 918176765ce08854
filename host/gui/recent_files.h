// The File > Recent list: most recent first, at most ten, kept in
// config_folder()/recent-files.txt (one path a line).
#pragma once

#include <string>
#include <vector>

namespace adit::gui {

class RecentFiles {
 public:
  explicit RecentFiles(std::string store_path);
  const std::vector<std::string>& paths() const { return paths_; }
  void add(const std::string& path);  // moves it to the front and saves
  void clear();

 private:
  void save() const;
  std::string store_path_;
  std::vector<std::string> paths_;
};

}  // namespace adit::gui
