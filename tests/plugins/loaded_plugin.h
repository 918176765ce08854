// Loads a built plugin the way a host does, for the plugins' load tests:
// dlopen from the build's plugin folder, the handshake record, and the
// entry point run with a registrar that keeps each component's factory.
// Components made with create() must be destroyed before this object.
#pragma once

#include <adit/plugin.h>

#include <dlfcn.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace adit::test {

class LoadedPlugin {
 public:
  // file_name: e.g. "dxf_import.so", under ADIT_BUILD_PLUGIN_DIR. Throws
  // std::runtime_error with dlerror()'s words when a step fails.
  explicit LoadedPlugin(const std::string& file_name) {
    const std::string path = std::string(ADIT_BUILD_PLUGIN_DIR) + "/" + file_name;
    library_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library_) throw std::runtime_error("dlopen " + path + ": " + dlerror());
    info_ = static_cast<const PluginInfo*>(symbol(ADIT_PLUGIN_INFO_SYMBOL));
    auto entry = reinterpret_cast<void (*)(Registrar&)>(symbol(ADIT_PLUGIN_ENTRY_POINT));
    Collector collector;
    entry(collector);
    components_ = std::move(collector.added);
  }
  ~LoadedPlugin() { dlclose(library_); }
  LoadedPlugin(const LoadedPlugin&) = delete;
  LoadedPlugin& operator=(const LoadedPlugin&) = delete;

  const PluginInfo& info() const { return *info_; }
  // What the plugin registered, in order: interface kind and factory.
  const std::vector<std::pair<Kind, Registrar::Factory>>& components() const { return components_; }
  std::unique_ptr<Component> create(std::size_t index) const {
    return std::unique_ptr<Component>(components_.at(index).second());
  }

 private:
  struct Collector : Registrar {
    std::vector<std::pair<Kind, Factory>> added;
    void add(Kind kind, Factory factory) override { added.emplace_back(kind, factory); }
  };
  void* symbol(const char* name) const {
    void* found = dlsym(library_, name);
    if (!found) throw std::runtime_error(std::string("plugin has no symbol ") + name);
    return found;
  }

  void* library_ = nullptr;
  const PluginInfo* info_ = nullptr;
  std::vector<std::pair<Kind, Registrar::Factory>> components_;
};

}  // namespace adit::test
