// What the plugin registry reports: one LibraryEntry per library file found
// (loaded or refused, with the reason) and one ComponentEntry per component a
// loaded library registered. Plain data, safe to copy and to keep after the
// registry is gone.
#pragma once

#include <adit/component.h>
#include <adit/parameters.h>

#include <string>
#include <vector>

namespace adit::core {

struct ComponentEntry {
  Kind kind = Kind::Importer;
  std::string id;           // what --plugin and model files name
  std::string name;
  std::string description;
  std::string plugin_id;    // the handshake id of the library, "adit.surface_io"
  std::string plugin_path;  // the library file
  std::vector<ParamDesc> parameters;
  std::vector<std::string> extensions;  // importers only: ".obj", ".stl", ...
};

struct LibraryEntry {
  std::string path;
  bool loaded = false;
  std::string reason;  // why it was refused; empty when loaded
  // From the handshake record; empty when the file has none.
  std::string id;
  std::string name;
  std::string version;      // the plugin's own version
  std::string kinds;        // as declared: "importer,mesher"
  std::string sdk_version;  // the SDK it was built for: "1.0"
  std::vector<std::string> component_ids;  // loaded libraries only
};

}  // namespace adit::core
