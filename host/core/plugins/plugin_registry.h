// The plugin registry: finds plugin libraries in the standard folders, reads
// each one's handshake record from the file without running any of its code,
// runs a compatible library's code first in a child process (the probe,
// library_probe.h; verdicts cached by probe_cache.h), loads those the probe
// accepted with Boost.DLL and lists every library as loaded or refused, with
// the reason.
//
//   PluginRegistry registry(PluginRegistry::standard_folders());
//   registry.rescan();
//   auto importer = registry.create<adit::Importer>("adit.importer.surface");
//
// Objects from create() are host-side proxies that guard every call and hold
// their library loaded until the last of them is destroyed, so a library is
// never unloaded while its code is in use.
#pragma once

#include "core/plugins/plugin_entries.h"
#include "core/plugins/probe_cache.h"

#include <adit/component.h>
#include <adit/error.h>
#include <adit/plugin.h>

#include <chrono>
#include <memory>
#include <type_traits>
#include <string>
#include <vector>

namespace adit::core {

class LoadedLibrary;

// How a library's code is first run: in the probe program, or (only in the
// probe program itself) in this process.
struct ProbeSettings {
  std::string program;     // adit-plugin-probe; empty: load in this process
  std::string cache_file;  // verdicts kept between runs; empty: none kept
  std::chrono::milliseconds timeout{5000};

  // The probe beside the running program (else $ADIT_PLUGIN_PROBE, else
  // the build tree's), with the standard cache file (ProbeCache).
  static ProbeSettings standard();
  static ProbeSettings in_process() { return {"", "", std::chrono::milliseconds(0)}; }
};

class PluginRegistry {
 public:
  // Folders are scanned in the order given; nothing is scanned until rescan().
  explicit PluginRegistry(std::vector<std::string> folders = {},
                          ProbeSettings probe = ProbeSettings::standard());
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // In search order: the build's plugin folder (exe_dir/../plugins), the
  // installed one (exe_dir/../lib/adit/plugins), the per-user one
  // ($XDG_DATA_HOME or ~/.local/share)/adit/plugins, then each folder of
  // ADIT_PLUGIN_PATH (colon-separated). exe_dir is the running program's.
  static std::vector<std::string> standard_folders();

  const std::vector<std::string>& folders() const { return folders_; }
  const ProbeSettings& probe_settings() const { return probe_; }
  // How many probe processes this registry started (cached verdicts start none).
  std::size_t probes_started() const { return probes_started_; }

  // Scans every folder for *.so files. Libraries already loaded stay loaded
  // (their objects may be alive); refused ones are examined again, and new
  // files are examined and loaded. Missing folders are skipped silently.
  void rescan();
  // Examines and loads exactly one file (what `adit conformance` does).
  // Returns (a copy of) its entry; entry.loaded tells whether it was accepted.
  LibraryEntry load_file(const std::string& path);

  // Every library seen, in scan order. References and pointers into these
  // lists stay valid until the next rescan() or load_file().
  const std::vector<LibraryEntry>& libraries() const { return libraries_; }
  // Every component of loaded libraries, in scan order.
  const std::vector<ComponentEntry>& components() const { return components_; }
  std::vector<ComponentEntry> components(Kind kind) const;
  // nullptr when no loaded component has that id.
  const ComponentEntry* find(const std::string& component_id) const;

  // The first importer (in scan order) that lists the file's extension
  // (case-insensitive). Throws adit::Error naming the extension and the
  // importers available.
  const ComponentEntry& importer_for_file(const std::string& path) const;

  // A new object of the component, as its host-side proxy
  // (guarded_components.h): every call into it goes through the plugin
  // boundary and it holds its library loaded. Throws adit::Error when there
  // is no component of that id and kind ("no importer 'x'; available: a, b")
  // or when the plugin's constructor throws (the message names the plugin).
  template <class T>
  std::shared_ptr<T> create(const std::string& component_id) const {
    std::shared_ptr<T> object =
        std::dynamic_pointer_cast<T>(create_component(component_id, kind_of<T>()));
    if (!object) throw Error("'" + component_id + "' does not implement the " + kind_name(kind_of<T>()) + " interface");
    return object;
  }
  std::shared_ptr<Component> create_component(const std::string& component_id, Kind kind) const;
  // The plugin's own object without a proxy (it still holds its library):
  // only for `adit conformance`, which checks what the plugin itself throws.
  std::shared_ptr<Component> create_unguarded(const std::string& component_id, Kind kind) const;

 private:
  template <class T>
  static constexpr Kind kind_of() {
    if constexpr (std::is_base_of_v<Importer, T>) return Kind::Importer;
    else if constexpr (std::is_base_of_v<Mesher, T>) return Kind::Mesher;
    else if constexpr (std::is_base_of_v<Solver, T>) return Kind::Solver;
    else if constexpr (std::is_base_of_v<Interpolator, T>) return Kind::Interpolator;
    else if constexpr (std::is_base_of_v<Visualizer, T>) return Kind::Visualizer;
    else {
      static_assert(std::is_base_of_v<FailureCriterion, T>, "not an Adit interface");
      return Kind::FailureCriterion;
    }
  }
  struct Factory;

  // The plugin's new object (the caller owns it) and, in `library`, the
  // library it must not outlive.
  Component* make_object(const std::string& component_id, Kind kind,
                         std::shared_ptr<LoadedLibrary>& library) const;
  void examine(const std::string& path);
  // The probe's verdict on the library, from the cache or a new probe.
  ProbeVerdict probe_verdict(const std::string& path);
  void forget_refused();

  std::vector<std::string> folders_;
  ProbeSettings probe_;
  ProbeCache cache_;
  std::size_t probes_started_ = 0;
  std::vector<LibraryEntry> libraries_;
  std::vector<ComponentEntry> components_;
  std::vector<std::shared_ptr<LoadedLibrary>> loaded_;
  std::vector<Factory> factories_;  // parallel to components_
};

}  // namespace adit::core
