// The handshake: what the registry learns from a plugin file before any of
// its code runs, and whether the host may load it. Reads the PluginInfo
// record from the ".adit_plugin" section and checks magic, SDK version, data
// layout and the entry point.
#pragma once

#include "core/plugins/plugin_entries.h"

#include <adit/plugin_info.h>

#include <cstdint>

#include <string>

namespace adit::core {

struct Handshake {
  bool compatible = false;
  std::string reason;  // why not, e.g. "built for SDK 2.0, host has 1.0"
  // Metadata from the record (empty when there is no valid record).
  std::string id, name, version, kinds, sdk_version;
};

// Empty when a plugin with this record may be loaded by a host of that SDK
// version and layout, otherwise the reason ("built for SDK 2.3, newer than
// the host's 2.1", "data layout differs (slot 3: ...)"): the versioning rule
// of docs/plugins.md.
std::string handshake_problem(const PluginInfo& info, std::uint32_t host_major, std::uint32_t host_minor,
                              const LayoutSignature& host_layout);

// Never throws for a bad file: every problem becomes reason.
Handshake read_handshake(const std::string& path);

// Copies the handshake's metadata and verdict into a registry entry.
void fill_entry(LibraryEntry& entry, const Handshake& handshake);

}  // namespace adit::core
