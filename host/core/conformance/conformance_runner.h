// `adit conformance`: loads one plugin library, finds which interfaces it
// implements, and runs the generic checks and each kind's batteries on every
// component it registered.
#pragma once

#include "core/conformance/battery.h"
#include "core/conformance/report.h"
#include "core/plugins/plugin_entries.h"

#include <string>

namespace adit::core::conformance {

struct ConformanceRun {
  LibraryEntry library;  // as the registry saw it; refused: nothing else ran
  Report report;
};

// context.work_dir may be empty: a temporary folder is made and removed.
ConformanceRun run_conformance(const std::string& plugin_file, BatteryContext context = {});

}  // namespace adit::core::conformance
