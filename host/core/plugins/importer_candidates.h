// Which importer reads a file when none is named: several may list one
// extension (a ".csv" is an event catalogue, a sensor list, a ray list or
// grid points), so each that lists it is tried in scan order until one
// accepts the file, and a refusal by all names every importer's reason.
#pragma once

#include "core/plugins/plugin_registry.h"

#include <adit/error.h>

#include <exception>
#include <string>
#include <vector>

namespace adit::core {

// The importer `id` names (throws adit::Error listing the importers when it
// names none), or when id is empty every importer that lists the file's
// extension, case-insensitively, in scan order (throws as
// PluginRegistry::importer_for_file when none does).
std::vector<ComponentEntry> importer_candidates(const PluginRegistry& registry,
                                                const std::string& id, const std::string& path);

// read(entry) with each candidate in turn; the first result that comes back
// is the answer. A lone candidate's error passes unchanged; when several
// refuse, adit::Error lists each one's reason. Cancelled and NotEnoughMemory
// end the tries at once.
template <class Read>
auto read_with_first_accepting(const std::vector<ComponentEntry>& candidates,
                               const std::string& path, Read&& read)
    -> decltype(read(candidates.front())) {
  std::string reasons;
  for (const ComponentEntry& candidate : candidates) {
    try {
      return read(candidate);
    } catch (const Cancelled&) {
      throw;
    } catch (const NotEnoughMemory&) {
      throw;
    } catch (const std::exception& e) {
      if (candidates.size() == 1) throw;
      reasons += "\n  " + candidate.id + ": " + e.what();
    }
  }
  throw Error(path + ": none of the " + std::to_string(candidates.size()) +
              " importers that read its extension accepts it:" + reasons);
}

}  // namespace adit::core
