#include "gui/recent_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace adit::gui {

constexpr std::size_t kMaxRecent = 10;

RecentFiles::RecentFiles(std::string store_path) : store_path_(std::move(store_path)) {
  std::ifstream in(store_path_);
  for (std::string line; std::getline(in, line) && paths_.size() < kMaxRecent;)
    if (!line.empty()) paths_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
  std::error_code error;
  std::string absolute = std::filesystem::absolute(path, error).lexically_normal().string();
  if (error) absolute = path;
  paths_.erase(std::remove(paths_.begin(), paths_.end(), absolute), paths_.end());
  paths_.insert(paths_.begin(), absolute);
  if (paths_.size() > kMaxRecent) paths_.resize(kMaxRecent);
  save();
}

void RecentFiles::clear() {
  paths_.clear();
  save();
}

void RecentFiles::save() const {
  // Losing the list is harmless; no error is reported.
  std::ofstream out(store_path_, std::ios::trunc);
  for (const std::string& p : paths_) out << p << "\n";
}

}  // namespace adit::gui
