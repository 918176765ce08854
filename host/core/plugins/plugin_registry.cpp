#include "core/plugins/plugin_registry.h"

#include "core/plugins/guarded_components.h"
#include "core/plugins/handshake.h"
#include "core/plugins/kind_names.h"
#include "core/plugins/library_probe.h"
#include "core/plugins/loaded_library.h"
#include "core/plugins/plugin_boundary.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>

namespace fs = std::filesystem;

namespace adit::core {

struct PluginRegistry::Factory {
  Registrar::Factory make;
  std::shared_ptr<LoadedLibrary> library;
};

namespace {

std::string canonical_or_same(const std::string& path) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(path, error);
  return error ? path : canonical.string();
}

std::vector<std::string> split_kinds(const std::string& kinds) {
  std::vector<std::string> names;
  std::string current;
  for (char c : kinds + ",") {
    if (c == ',') {
      if (!current.empty()) names.push_back(current);
      current.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      current += c;
    }
  }
  return names;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool implements(Kind kind, const Component* object) {
  switch (kind) {
    case Kind::Importer: return dynamic_cast<const Importer*>(object) != nullptr;
    case Kind::Mesher: return dynamic_cast<const Mesher*>(object) != nullptr;
    case Kind::Solver: return dynamic_cast<const Solver*>(object) != nullptr;
    case Kind::Interpolator: return dynamic_cast<const Interpolator*>(object) != nullptr;
    case Kind::Visualizer: return dynamic_cast<const Visualizer*>(object) != nullptr;
    case Kind::FailureCriterion: return dynamic_cast<const FailureCriterion*>(object) != nullptr;
  }
  return false;
}

// Constructs each registered component once to read its description. Throws
// adit::Error naming the component at fault.
std::vector<ComponentEntry> describe(const std::vector<Registration>& registrations,
                                     const LibraryEntry& library) {
  const std::vector<std::string> declared = split_kinds(library.kinds);
  std::vector<ComponentEntry> entries;
  for (std::size_t i = 0; i < registrations.size(); ++i) {
    const Registration& r = registrations[i];
    const std::string what = std::string(kind_name(r.kind)) + " #" + std::to_string(i + 1);
    auto describe_one = [&] {
      std::unique_ptr<Component> object(r.factory());
      if (!object) throw Error("its factory returned null");
      ComponentEntry e;
      e.kind = r.kind;
      e.id = object->id();
      e.name = object->name();
      e.description = object->description();
      e.parameters = object->parameters();
      if (!implements(r.kind, object.get())) throw Error("it does not implement the interface of its kind");
      if (auto importer = dynamic_cast<const Importer*>(object.get())) {
        for (const std::string& extension : importer->extensions()) e.extensions.push_back(lower(extension));
      }
      return e;
    };
    ComponentEntry entry;
    // Messages are copied out before the plugin's exception object is freed.
    try {
      entry = describe_one();
    } catch (const std::exception& e) {
      throw Error("creating " + what + " failed: " + std::string(e.what()));
    } catch (...) {
      throw Error("creating " + what + " failed with an unknown exception");
    }
    if (entry.id.empty()) throw Error(what + " has an empty id");
    if (std::find(declared.begin(), declared.end(), kind_name(r.kind)) == declared.end()) {
      throw Error("registers " + what + " '" + entry.id + "' but its handshake declares kinds '" +
                  library.kinds + "'");
    }
    entry.plugin_id = library.id;
    entry.plugin_path = library.path;
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace

PluginRegistry::PluginRegistry(std::vector<std::string> folders, ProbeSettings probe)
    : folders_(std::move(folders)), probe_(std::move(probe)), cache_(probe_.cache_file) {}

PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::forget_refused() {
  libraries_.erase(std::remove_if(libraries_.begin(), libraries_.end(),
                                  [](const LibraryEntry& e) { return !e.loaded; }),
                   libraries_.end());
}

void PluginRegistry::rescan() {
  forget_refused();
  for (const std::string& folder : folders_) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) continue;
    std::vector<std::string> files;
    for (const fs::directory_entry& item : fs::directory_iterator(folder, error)) {
      if (item.path().extension() == ".so" && item.is_regular_file(error)) files.push_back(item.path().string());
    }
    std::sort(files.begin(), files.end());  // the same order on every machine
    for (const std::string& file : files) examine(file);
  }
  cache_.save();
}

LibraryEntry PluginRegistry::load_file(const std::string& path) {
  examine(path);
  cache_.save();
  const std::string canonical = canonical_or_same(path);
  for (const LibraryEntry& entry : libraries_)
    if (entry.path == canonical) return entry;
  throw Error("cannot read " + path);
}

void PluginRegistry::examine(const std::string& file) {
  const std::string path = canonical_or_same(file);
  // The same file through two folders, or a rescan: one entry, kept as is.
  auto seen = std::find_if(libraries_.begin(), libraries_.end(),
                           [&](const LibraryEntry& e) { return e.path == path; });
  if (seen != libraries_.end()) return;

  LibraryEntry entry;
  entry.path = path;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    entry.reason = fs::exists(path, error) ? "not a regular file" : "no such file";
    libraries_.push_back(std::move(entry));
    return;
  }
  fill_entry(entry, read_handshake(path));
  if (!entry.reason.empty()) {
    libraries_.push_back(std::move(entry));
    return;
  }
  for (const LibraryEntry& other : libraries_) {
    if (other.loaded && other.id == entry.id) {
      entry.reason = "plugin '" + entry.id + "' is already loaded from " + other.path;
      libraries_.push_back(std::move(entry));
      return;
    }
  }

  // The library's code runs first in the probe: one that crashes, hangs or
  // throws there is never loaded here.
  if (!probe_.program.empty()) {
    const ProbeVerdict verdict = probe_verdict(path);
    if (!verdict.accepted) {
      entry.reason = verdict.reason;
      libraries_.push_back(std::move(entry));
      return;
    }
  }

  // From here on the plugin's own code runs: its static initializers, its
  // entry point and its constructors. Any failure refuses the whole library.
  std::vector<ComponentEntry> described;
  std::vector<Registration> registrations;
  std::shared_ptr<LoadedLibrary> library;
  try {
    library = std::make_shared<LoadedLibrary>(path);
    registrations = library->register_components();
    described = describe(registrations, entry);
    for (std::size_t i = 0; i < described.size(); ++i) {
      const std::string& id = described[i].id;
      for (std::size_t j = 0; j < i; ++j)
        if (described[j].id == id) throw Error("registers component id '" + id + "' twice");
      if (const ComponentEntry* other = find(id))
        throw Error("component id '" + id + "' is already provided by " + other->plugin_path);
    }
  } catch (const std::exception& e) {
    entry.reason = e.what();
    libraries_.push_back(std::move(entry));
    return;  // library (if loaded) is unloaded here: nothing of it is alive
  }

  entry.loaded = true;
  for (std::size_t i = 0; i < described.size(); ++i) {
    entry.component_ids.push_back(described[i].id);
    components_.push_back(std::move(described[i]));
    factories_.push_back({registrations[i].factory, library});
  }
  loaded_.push_back(library);
  libraries_.push_back(std::move(entry));
}

ProbeVerdict PluginRegistry::probe_verdict(const std::string& path) {
  if (std::optional<ProbeVerdict> cached = cache_.find(path)) return *cached;
  ++probes_started_;
  ProbeVerdict verdict = probe_library(probe_.program, path, probe_.timeout);
  if (verdict.conclusive) cache_.store(path, verdict);
  return verdict;
}

std::vector<ComponentEntry> PluginRegistry::components(Kind kind) const {
  std::vector<ComponentEntry> result;
  for (const ComponentEntry& c : components_)
    if (c.kind == kind) result.push_back(c);
  return result;
}

const ComponentEntry* PluginRegistry::find(const std::string& component_id) const {
  for (const ComponentEntry& c : components_)
    if (c.id == component_id) return &c;
  return nullptr;
}

namespace {

std::string id_list(const std::vector<ComponentEntry>& entries) {
  if (entries.empty()) return "none";
  std::string text;
  for (const ComponentEntry& e : entries) text += (text.empty() ? "" : ", ") + e.id;
  return text;
}

}  // namespace

const ComponentEntry& PluginRegistry::importer_for_file(const std::string& path) const {
  const std::string extension = lower(fs::path(path).extension().string());
  for (const ComponentEntry& c : components_) {
    if (c.kind != Kind::Importer) continue;
    if (std::find(c.extensions.begin(), c.extensions.end(), extension) != c.extensions.end()) return c;
  }
  std::string known;
  for (const ComponentEntry& c : components_) {
    if (c.kind != Kind::Importer) continue;
    for (const std::string& e : c.extensions) known += (known.empty() ? "" : ", ") + e;
  }
  throw Error("no importer reads '" + (extension.empty() ? std::string("(no extension)") : extension) +
              "' files (" + path + "); importers read: " + (known.empty() ? "none loaded" : known));
}

Component* PluginRegistry::make_object(const std::string& component_id, Kind kind,
                                       std::shared_ptr<LoadedLibrary>& library) const {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const ComponentEntry& entry = components_[i];
    if (entry.id != component_id || entry.kind != kind) continue;
    const Factory& factory = factories_[i];
    Component* raw = call_plugin(component_id, [&] { return factory.make(); });
    if (!raw) throw Error("'" + component_id + "' could not be created (its factory returned null)");
    library = factory.library;
    return raw;
  }
  throw Error("no " + std::string(kind_name(kind)) + " '" + component_id +
              "'; available: " + id_list(components(kind)));
}

std::shared_ptr<Component> PluginRegistry::create_component(const std::string& component_id,
                                                            Kind kind) const {
  std::shared_ptr<LoadedLibrary> library;
  std::unique_ptr<Component> object(make_object(component_id, kind, library));
  return guard_component(kind, std::move(object), PluginLink{component_id, std::move(library)});
}

std::shared_ptr<Component> PluginRegistry::create_unguarded(const std::string& component_id,
                                                            Kind kind) const {
  std::shared_ptr<LoadedLibrary> library;
  Component* object = make_object(component_id, kind, library);
  // The deleter keeps the library loaded for as long as the object lives.
  return std::shared_ptr<Component>(object, [library](Component* c) { delete c; });
}

}  // namespace adit::core
