#include "core/plugins/registry_json.h"

#include "core/plugins/parameter_json.h"
#include "core/plugins/plugin_registry.h"

#include <nlohmann/json.hpp>

namespace adit::core {

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::string current;
  for (char c : text + ",") {
    if (c == ',') {
      if (!current.empty()) items.push_back(current);
      current.clear();
    } else if (c != ' ') {
      current += c;
    }
  }
  return items;
}

}  // namespace

nlohmann::json library_to_json(const LibraryEntry& library) {
  return {{"path", library.path},
          {"loaded", library.loaded},
          {"reason", library.reason},
          {"id", library.id},
          {"name", library.name},
          {"version", library.version},
          {"kinds", split_commas(library.kinds)},
          {"sdk_version", library.sdk_version},
          {"components", library.component_ids}};
}

nlohmann::json component_to_json(const ComponentEntry& component) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParamDesc& d : component.parameters) parameters.push_back(desc_to_json(d));
  return {{"kind", kind_name(component.kind)},
          {"id", component.id},
          {"name", component.name},
          {"description", component.description},
          {"plugin", component.plugin_id},
          {"plugin_path", component.plugin_path},
          {"extensions", component.extensions},
          {"parameters", parameters}};
}

nlohmann::json registry_to_json(const PluginRegistry& registry) {
  nlohmann::json libraries = nlohmann::json::array();
  for (const LibraryEntry& library : registry.libraries()) libraries.push_back(library_to_json(library));
  nlohmann::json components = nlohmann::json::array();
  for (const ComponentEntry& component : registry.components()) components.push_back(component_to_json(component));
  return {{"libraries", libraries}, {"components", components}};
}

}  // namespace adit::core
