#include "gui/recovery.h"

#include <filesystem>
#include <fstream>

namespace adit::gui {

Recovery::Recovery(std::string folder, std::chrono::seconds interval)
    : folder_(std::move(folder)),
      model_path_((std::filesystem::path(folder_) / "recovery.adit").string()),
      source_path_((std::filesystem::path(folder_) / "recovery.source").string()),
      interval_(interval),
      last_(std::chrono::steady_clock::now()) {}

bool Recovery::found() const {
  std::error_code error;
  return std::filesystem::is_regular_file(model_path_, error);
}

std::string Recovery::source_of_found() const {
  std::ifstream in(source_path_);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string Recovery::age_of_found() const {
  std::error_code error;
  const auto written = std::filesystem::last_write_time(model_path_, error);
  if (error) return "earlier";
  const auto age = std::chrono::duration_cast<std::chrono::minutes>(
      std::filesystem::file_time_type::clock::now() - written);
  if (age.count() < 1) return "less than a minute ago";
  if (age.count() < 120) return std::to_string(age.count()) + " minutes ago";
  return std::to_string(age.count() / 60) + " hours ago";
}

bool Recovery::due() const { return std::chrono::steady_clock::now() - last_ >= interval_; }

void Recovery::saved(const std::string& source_path) {
  std::ofstream(source_path_, std::ios::trunc) << source_path << "\n";
  last_ = std::chrono::steady_clock::now();
}

void Recovery::discard() {
  std::error_code error;
  std::filesystem::remove(model_path_, error);
  std::filesystem::remove(source_path_, error);
  last_ = std::chrono::steady_clock::now();
}

}  // namespace adit::gui
