// One plugin library loaded with Boost.DLL, shared by the registry and by
// every object its components made (see PluginRegistry::create), so it is
// unloaded only when the last of them is gone.
#pragma once

#include <adit/plugin.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace adit::core {

struct Registration {
  Kind kind;
  Registrar::Factory factory;
};

class LoadedLibrary {
 public:
  // Loads the file (its static initializers run). Throws adit::Error with
  // the loader's message. Call only after the handshake accepted the file.
  explicit LoadedLibrary(const std::string& path);
  ~LoadedLibrary();
  LoadedLibrary(const LoadedLibrary&) = delete;
  LoadedLibrary& operator=(const LoadedLibrary&) = delete;

  const std::string& path() const { return path_; }

  // Calls the plugin's adit_plugin_register and returns what it registered.
  // Throws adit::Error when the entry point is missing or throws.
  std::vector<Registration> register_components();

 private:
  struct Handle;
  std::string path_;
  std::unique_ptr<Handle> handle_;
};

}  // namespace adit::core
