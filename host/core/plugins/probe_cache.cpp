#include "core/plugins/probe_cache.h"

#include <adit/version.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace adit::core {

namespace {

// Verdicts of another host version are not reused: its probe may judge
// differently.
constexpr const char* kFormat = "adit-plugin-probes-1 " ADIT_SDK_VERSION_STRING;

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

ProbeCache::ProbeCache(std::string file) : file_(std::move(file)) {}

std::string ProbeCache::standard_file() {
  fs::path home = env("XDG_CACHE_HOME");
  if (home.empty() || home.is_relative()) {  // the XDG spec ignores relative values
    const std::string user_home = env("HOME");
    if (user_home.empty()) return {};
    home = fs::path(user_home) / ".cache";
  }
  return (home / "adit" / "plugin-probes.json").string();
}

std::optional<ProbeCache::Stamp> ProbeCache::stamp_of(const std::string& library) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(library, error);
  if (error) return std::nullopt;
  struct stat status {};
  if (::stat(library.c_str(), &status) != 0) return std::nullopt;
  Stamp stamp;
  stamp.size = size;
  stamp.mtime_ns =
      static_cast<std::int64_t>(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec;
  return stamp;
}

std::map<std::string, ProbeCache::Record> ProbeCache::read_file() const {
  std::map<std::string, Record> records;
  if (file_.empty()) return records;
  std::ifstream in(file_, std::ios::binary);
  if (!in) return records;
  try {
    const nlohmann::json cache = nlohmann::json::parse(in);
    if (cache.at("format") != kFormat) return records;
    for (const auto& [path, item] : cache.at("libraries").items()) {
      Record record;
      record.stamp.size = item.at("size").get<std::uintmax_t>();
      record.stamp.mtime_ns = item.at("mtime_ns").get<std::int64_t>();
      record.verdict.accepted = item.at("accepted").get<bool>();
      record.verdict.reason = item.at("reason").get<std::string>();
      records[path] = record;
    }
  } catch (const std::exception&) {
    return {};  // corrupt: as if there were none; the next save rewrites it
  }
  return records;
}

void ProbeCache::load_once() {
  if (loaded_) return;
  loaded_ = true;
  records_ = read_file();
}

std::optional<ProbeVerdict> ProbeCache::find(const std::string& library) {
  load_once();
  const auto record = records_.find(library);
  if (record == records_.end()) return std::nullopt;
  const std::optional<Stamp> now = stamp_of(library);
  if (!now || !(*now == record->second.stamp)) return std::nullopt;
  return record->second.verdict;
}

void ProbeCache::store(const std::string& library, const ProbeVerdict& verdict) {
  load_once();
  const std::optional<Stamp> now = stamp_of(library);
  if (!now) return;
  records_[library] = stored_[library] = Record{*now, verdict};
  changed_ = true;
}

void ProbeCache::save() {
  if (!changed_ || file_.empty()) return;
  changed_ = false;
  std::map<std::string, Record> merged = read_file();
  for (const auto& [path, record] : stored_) merged[path] = record;
  nlohmann::json libraries = nlohmann::json::object();
  for (const auto& [path, record] : merged) {
    std::error_code error;
    if (!fs::exists(path, error)) continue;
    libraries[path] = {{"size", record.stamp.size},
                       {"mtime_ns", record.stamp.mtime_ns},
                       {"accepted", record.verdict.accepted},
                       {"reason", record.verdict.reason}};
  }
  const nlohmann::json cache = {{"format", kFormat}, {"libraries", libraries}};

  std::error_code error;
  const fs::path target(file_);
  fs::create_directories(target.parent_path(), error);
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + "." +
                                                     std::to_string(::getpid()) + ".tmp");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << cache.dump(1) << "\n";
    out.flush();
    if (!out) {
      fs::remove(temporary, error);
      return;
    }
  }
  fs::rename(temporary, target, error);
  if (error) fs::remove(temporary, error);
}

}  // namespace adit::core
