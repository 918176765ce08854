#include "gui/recovery.h"

#include <algorithm>
#include <fstream>
#include <random>

#include <unistd.h>

namespace adit::gui {
namespace {

namespace fs = std::filesystem;

// Unique per session, also for two sessions started in the same second.
std::string session_name() {
  std::random_device device;
  return "recovery-" + std::to_string(::getpid()) + "-" + std::to_string(device());
}

std::string absolute_text(const std::string& path) {
  if (path.empty()) return path;
  std::error_code error;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), error);
  return error ? path : p.string();
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

Recovery::Recovery(std::string folder, std::chrono::seconds interval)
    : folder_(std::move(folder)), interval_(interval), last_(std::chrono::steady_clock::now()) {
  const std::string name = session_name();
  model_path_ = (fs::path(folder_) / (name + ".adit")).string();
  source_path_ = (fs::path(folder_) / (name + ".source")).string();
}

bool Recovery::due() const { return std::chrono::steady_clock::now() - last_ >= interval_; }

void Recovery::saved(const std::string& source_path) {
  std::ofstream(source_path_, std::ios::trunc) << source_path << "\n";
  last_ = std::chrono::steady_clock::now();
}

void Recovery::discard() {
  std::error_code error;
  fs::remove(model_path_, error);
  fs::remove(source_path_, error);
  last_ = std::chrono::steady_clock::now();
}

std::vector<RecoveredWork> Recovery::left_behind() const {
  std::vector<RecoveredWork> found;
  std::error_code error;
  for (fs::directory_iterator it(folder_, error), end; !error && it != end; it.increment(error)) {
    const fs::path file = it->path();
    if (file.extension() != ".adit" || file.string() == model_path_) continue;
    const std::string stem = file.stem().string();
    if (stem != "recovery" && stem.rfind("recovery-", 0) != 0) continue;
    std::error_code time_error;
    RecoveredWork work;
    work.model_path = file.string();
    work.source_path = fs::path(file).replace_extension(".source").string();
    work.source = first_line(work.source_path);
    work.written = fs::last_write_time(file, time_error);
    if (!time_error) found.push_back(std::move(work));
  }
  std::sort(found.begin(), found.end(), [](const RecoveredWork& a, const RecoveredWork& b) {
    return a.written != b.written ? a.written > b.written : a.model_path < b.model_path;
  });
  return found;
}

std::optional<RecoveredWork> Recovery::left_for(const std::string& source) const {
  const std::string wanted = absolute_text(source);
  for (const RecoveredWork& work : left_behind())
    if (!work.source.empty() && absolute_text(work.source) == wanted) return work;
  return std::nullopt;
}

std::optional<RecoveredWork> Recovery::newest_left() const {
  std::vector<RecoveredWork> all = left_behind();
  if (all.empty()) return std::nullopt;
  return all.front();
}

void Recovery::remove(const RecoveredWork& work) {
  std::error_code error;
  fs::remove(work.model_path, error);
  fs::remove(work.source_path, error);
}

std::string Recovery::age(const RecoveredWork& work) {
  const auto minutes = std::chrono::duration_cast<std::chrono::minutes>(
      fs::file_time_type::clock::now() - work.written);
  if (minutes.count() < 1) return "less than a minute ago";
  if (minutes.count() < 120) return std::to_string(minutes.count()) + " minutes ago";
  return std::to_string(minutes.count() / 60) + " hours ago";
}

}  // namespace adit::gui
