// The checks every component passes whatever its kind: a usable id and name,
// and parameter descriptions a form and --param can rely on.
#pragma once

#include "core/conformance/battery.h"
#include "core/conformance/report.h"
#include "core/plugins/plugin_entries.h"

#include <vector>

namespace adit::core::conformance {

// Checks on the whole library: it registered something, and ids are unique.
void check_library(const LibraryEntry& library, const std::vector<ComponentEntry>& components,
                   Report& report);

// Checks on one component; make creates fresh objects of it.
void check_component(const ComponentEntry& entry, const ComponentFactory& make, Report& report);

}  // namespace adit::core::conformance
