#include "importer_choice.h"

#include <adit/importer.h>

namespace adit::cli {

const core::ComponentEntry& choose_importer(const core::PluginRegistry& registry,
                                            const std::string& id, const std::string& file) {
  if (id.empty()) return registry.importer_for_file(file);
  const core::ComponentEntry* found = registry.find(id);
  if (!found || found->kind != Kind::Importer)
    registry.create<Importer>(id);  // throws, listing importers
  return *found;
}

}  // namespace adit::cli
