// The importer a command reads a file with: the one `--plugin ID` names, or
// else the first that lists the file's extension.
#pragma once

#include "core/plugins/plugin_registry.h"

#include <string>

namespace adit::cli {

// Throws adit::Error listing the importers when `id` names none, or naming
// the extension when no importer reads it. "" chooses by extension.
const core::ComponentEntry& choose_importer(const core::PluginRegistry& registry,
                                            const std::string& id, const std::string& file);

}  // namespace adit::cli
