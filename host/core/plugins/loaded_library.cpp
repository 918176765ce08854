#include "core/plugins/loaded_library.h"

#include <boost/dll/shared_library.hpp>

#include <exception>

namespace adit::core {

namespace {

// Collects what adit_plugin_register adds; nothing is constructed yet.
class CollectingRegistrar final : public Registrar {
 public:
  void add(Kind kind, Factory factory) override {
    if (!factory) throw Error("registered a null factory");
    registrations.push_back({kind, factory});
  }
  std::vector<Registration> registrations;
};

}  // namespace

struct LoadedLibrary::Handle {
  boost::dll::shared_library library;
};

LoadedLibrary::LoadedLibrary(const std::string& path) : path_(path) {
  try {
    handle_ = std::make_unique<Handle>();
    handle_->library.load(path, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw Error("cannot load the library: " + std::string(e.what()));
  }
}

LoadedLibrary::~LoadedLibrary() = default;

std::vector<Registration> LoadedLibrary::register_components() {
  using EntryPoint = void(Registrar&);
  if (!handle_->library.has(ADIT_PLUGIN_ENTRY_POINT)) throw Error("no entry point " ADIT_PLUGIN_ENTRY_POINT);
  EntryPoint& entry = handle_->library.get<EntryPoint>(ADIT_PLUGIN_ENTRY_POINT);
  CollectingRegistrar registrar;
  // Messages are copied out before the plugin's exception object is freed.
  try {
    entry(registrar);
  } catch (const std::exception& e) {
    throw Error(ADIT_PLUGIN_ENTRY_POINT " threw: " + std::string(e.what()));
  } catch (...) {
    throw Error(ADIT_PLUGIN_ENTRY_POINT " threw an unknown exception");
  }
  return std::move(registrar.registrations);
}

}  // namespace adit::core
