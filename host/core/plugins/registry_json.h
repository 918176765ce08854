// The registry as JSON, the stable shape of `adit plugins --json` (and the
// library part of `adit conformance --json`), documented in docs/plugins.md:
//   {"libraries": [{"path","loaded","reason","id","name","version","kinds",
//                   "sdk_version","components"}],
//    "components": [{"kind","id","name","description","plugin","plugin_path",
//                    "extensions","parameters": [desc_to_json...]}]}
#pragma once

#include "core/plugins/plugin_entries.h"

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace adit::core {

class PluginRegistry;

nlohmann::json library_to_json(const LibraryEntry& library);
nlohmann::json component_to_json(const ComponentEntry& component);
nlohmann::json registry_to_json(const PluginRegistry& registry);

}  // namespace adit::core
