#include "core/plugins/importer_candidates.h"

#include <adit/importer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace adit::core {

std::vector<ComponentEntry> importer_candidates(const PluginRegistry& registry,
                                                const std::string& id, const std::string& path) {
  if (!id.empty()) {
    const ComponentEntry* found = registry.find(id);
    if (!found || found->kind != Kind::Importer)
      registry.create<Importer>(id);  // throws, listing importers
    return {*found};
  }
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::vector<ComponentEntry> candidates;
  for (const ComponentEntry& entry : registry.components(Kind::Importer))
    if (std::find(entry.extensions.begin(), entry.extensions.end(), extension) !=
        entry.extensions.end())
      candidates.push_back(entry);
  if (candidates.empty())
    candidates.push_back(registry.importer_for_file(path));  // throws, naming the extension
  return candidates;
}

}  // namespace adit::core
