#include "core/plugins/handshake.h"

#include "core/plugins/elf_file.h"

#include <adit/plugin.h>
#include <adit/version.h>

#include <cstring>
#include <exception>

namespace adit::core {

namespace {

// What each layout slot measures, for the refusal message.
const char* const kSlotNames[kLayoutSlots] = {
    "std::string", "std::vector<double>", "Vec3",      "Polyline",       "TriangleSurface",
    "Grid3D",      "ParamValue",          "ParamDesc", "RenderGeometry", "SolveProblem"};

// A fixed-size char field as a string, stopping at the first NUL or the end.
template <std::size_t N>
std::string field(const char (&text)[N]) {
  return std::string(text, strnlen(text, N));
}

std::string version_text(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

// Empty when compatible, otherwise the reason.
std::string check_record(const PluginInfo& info) {
  const std::string host = version_text(ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR);
  const std::string plugin = version_text(info.sdk_major, info.sdk_minor);
  if (info.sdk_major != ADIT_SDK_VERSION_MAJOR)
    return "built for SDK " + plugin + ", host has " + host;
  if (info.sdk_minor > ADIT_SDK_VERSION_MINOR)
    return "built for SDK " + plugin + ", newer than the host's " + host;
  const LayoutSignature host_layout = current_layout();
  for (int slot = 0; slot < kLayoutSlots; ++slot) {
    if (info.layout.slot[slot] != host_layout.slot[slot]) {
      return "data layout differs (slot " + std::to_string(slot) + ": plugin " +
             std::to_string(info.layout.slot[slot]) + ", host " +
             std::to_string(host_layout.slot[slot]) + "; sizeof " + kSlotNames[slot] +
             "): built with another compiler, standard library or SDK";
    }
  }
  return {};
}

}  // namespace

Handshake read_handshake(const std::string& path) {
  Handshake result;
  try {
    ElfFile elf(path);
    std::optional<std::vector<char>> bytes = elf.section(ADIT_PLUGIN_SECTION);
    if (!bytes) {
      result.reason = "not an Adit plugin (no " ADIT_PLUGIN_SECTION " section)";
      return result;
    }
    if (bytes->size() < sizeof(PluginInfo)) {
      result.reason = "not an Adit plugin (the " ADIT_PLUGIN_SECTION " section is too short: " +
                      std::to_string(bytes->size()) + " bytes, expected " +
                      std::to_string(sizeof(PluginInfo)) + ")";
      return result;
    }
    PluginInfo info;
    std::memcpy(&info, bytes->data(), sizeof info);
    if (std::memcmp(info.magic, kPluginMagic, sizeof info.magic) != 0) {
      result.reason = "not an Adit plugin (bad magic in the " ADIT_PLUGIN_SECTION " section)";
      return result;
    }
    result.id = field(info.id);
    result.name = field(info.name);
    result.version = field(info.version);
    result.kinds = field(info.kinds);
    result.sdk_version = version_text(info.sdk_major, info.sdk_minor);
    result.reason = check_record(info);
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
