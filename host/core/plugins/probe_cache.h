// What the plugin probe said about each library file, kept between runs so
// a library is probed once, not at every start. Keyed by the file's path,
// size and modification time: a changed file is probed again. The cache is
// one JSON file ($XDG_CACHE_HOME/adit/plugin-probes.json, or
// ~/.cache/adit/...); an unreadable or corrupt one is ignored and rewritten,
// and it is written atomically (a temporary file renamed over it), so
// programs running at once never see half of one.
#pragma once

#include "core/plugins/library_probe.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace adit::core {

class ProbeCache {
 public:
  // An empty path keeps nothing between runs.
  explicit ProbeCache(std::string file = {});

  // $XDG_CACHE_HOME/adit/plugin-probes.json, or ~/.cache/adit/...; empty
  // when neither is set.
  static std::string standard_file();

  const std::string& file() const { return file_; }

  // The verdict recorded for the library as it is now (same size and
  // modification time), if any.
  std::optional<ProbeVerdict> find(const std::string& library);
  void store(const std::string& library, const ProbeVerdict& verdict);
  // Writes the cache when store() changed it, merged with what another
  // program may have written meanwhile; entries of files that are gone are
  // dropped. Failing to write only costs a probe next time.
  void save();

 private:
  struct Stamp {
    std::uintmax_t size = 0;
    std::int64_t mtime_ns = 0;
    bool operator==(const Stamp& o) const { return size == o.size && mtime_ns == o.mtime_ns; }
  };
  struct Record {
    Stamp stamp;
    ProbeVerdict verdict;
  };
  static std::optional<Stamp> stamp_of(const std::string& library);
  std::map<std::string, Record> read_file() const;
  void load_once();

  std::string file_;
  bool loaded_ = false;
  bool changed_ = false;
  std::map<std::string, Record> records_;
  std::map<std::string, Record> stored_;  // this run's probes, for the merge
};

}  // namespace adit::core
