#include "core/plugins/handshake.h"

#include "core/plugins/elf_file.h"

#include <adit/plugin.h>
#include <adit/version.h>

#include <cstddef>
#include <cstring>
#include <exception>

namespace adit::core {

namespace {

// A fixed-size char field as a string, stopping at the first NUL or the end.
template <std::size_t N>
std::string field(const char (&text)[N]) {
  return std::string(text, strnlen(text, N));
}

std::string version_text(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

// The part of the record every SDK version writes in the same place.
struct RecordPrefix {
  char magic[8];
  std::uint32_t sdk_major;
  std::uint32_t sdk_minor;
};
static_assert(offsetof(PluginInfo, sdk_minor) == offsetof(RecordPrefix, sdk_minor), "the record's prefix is fixed");

}  // namespace

std::string handshake_problem(const PluginInfo& info, std::uint32_t host_major, std::uint32_t host_minor,
                              const LayoutSignature& host_layout) {
  const std::string host = version_text(host_major, host_minor);
  const std::string plugin = version_text(info.sdk_major, info.sdk_minor);
  if (info.sdk_major != host_major) return "built for SDK " + plugin + ", host has " + host;
  if (info.sdk_minor > host_minor) return "built for SDK " + plugin + ", newer than the host's " + host;
  // Slots are only appended within a major: a plugin of the host's minor
  // lists them all, an older minor a prefix.
  const std::uint32_t count = info.layout.count;
  const bool count_fits = info.sdk_minor == host_minor ? count == host_layout.count : count <= host_layout.count;
  if (!count_fits || count > static_cast<std::uint32_t>(kLayoutCapacity))
    return "data layout differs (the plugin's record lists " + std::to_string(count) + " boundary types, SDK " +
           host + " has " + std::to_string(host_layout.count) + "): built with another SDK";
  for (std::uint32_t slot = 0; slot < count; ++slot) {
    if (info.layout.slot[slot] != host_layout.slot[slot]) {
      const std::string name = slot < static_cast<std::uint32_t>(kLayoutSlots) ? kLayoutSlotNames[slot] : "?";
      return "data layout differs (slot " + std::to_string(slot) + ": plugin " +
             std::to_string(info.layout.slot[slot]) + ", host " + std::to_string(host_layout.slot[slot]) +
             "; sizeof " + name + "): built with another compiler, standard library or SDK";
    }
  }
  return {};
}

Handshake read_handshake(const std::string& path) {
  Handshake result;
  try {
    ElfFile elf(path);
    std::optional<std::vector<char>> bytes = elf.section(ADIT_PLUGIN_SECTION);
    if (!bytes) {
      result.reason = "not an Adit plugin (no " ADIT_PLUGIN_SECTION " section)";
      return result;
    }
    RecordPrefix prefix{};
    if (bytes->size() >= sizeof prefix) std::memcpy(&prefix, bytes->data(), sizeof prefix);
    if (bytes->size() < sizeof prefix || std::memcmp(prefix.magic, kPluginMagic, sizeof prefix.magic) != 0) {
      result.reason = "not an Adit plugin (bad magic in the " ADIT_PLUGIN_SECTION " section)";
      return result;
    }
    result.sdk_version = version_text(prefix.sdk_major, prefix.sdk_minor);
    PluginInfo info{};
    const bool whole = bytes->size() >= sizeof info;
    if (whole) {
      // Shown for a refused library too; of another major version only a
      // best guess, as that version may lay out the rest otherwise.
      std::memcpy(&info, bytes->data(), sizeof info);
      result.id = field(info.id);
      result.name = field(info.name);
      result.version = field(info.version);
      result.kinds = field(info.kinds);
    }
    if (prefix.sdk_major != ADIT_SDK_VERSION_MAJOR) {
      result.reason = "built for SDK " + result.sdk_version + ", host has " ADIT_SDK_VERSION_STRING;
      return result;
    }
    if (!whole) {
      result.reason = "not an Adit plugin (the " ADIT_PLUGIN_SECTION " section is too short: " +
                      std::to_string(bytes->size()) + " bytes, expected " +
                      std::to_string(sizeof(PluginInfo)) + ")";
      return result;
    }
    result.reason = handshake_problem(info, ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR, current_layout());
    if (!result.reason.empty()) return result;
    if (result.id.empty()) {
      result.reason = "the handshake record has an empty plugin id";
      return result;
    }
    if (!elf.defines_dynamic_symbol(ADIT_PLUGIN_ENTRY_POINT)) {
      result.reason = "no entry point " ADIT_PLUGIN_ENTRY_POINT;
      return result;
    }
    result.compatible = true;
  } catch (const std::exception& e) {
    result.reason = e.what();
  }
  return result;
}

void fill_entry(LibraryEntry& entry, const Handshake& handshake) {
  entry.loaded = false;
  entry.reason = handshake.reason;
  entry.id = handshake.id;
  entry.name = handshake.name;
  entry.version = handshake.version;
  entry.kinds = handshake.kinds;
  entry.sdk_version = handshake.sdk_version;
}

}  // namespace adit::core
