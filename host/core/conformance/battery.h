// Conformance batteries: the contract tests for one interface kind. Each
// battery lives in its own file under host/core/conformance/ and registers
// itself, so a new kind's battery is one new file:
//
//   #include "core/conformance/battery.h"
//   namespace adit::core::conformance { namespace {
//   void run_mesher_battery(const ComponentFactory& make, const BatteryContext& context,
//                           Report& report) {
//     auto mesher = make_as<Mesher>(make);
//     report.expect(..., "mesher: triangles index valid nodes", "triangle 3 has node 99");
//   }
//   BatteryRegistration reg(Kind::Mesher, "mesher", run_mesher_battery);
//   } }
//
// A battery is run once per component of its kind. It must not let an
// exception escape for an expected failure; the runner still catches any
// exception and records it as a failed check naming the battery.
//
// Linking: adit_core is a static library, and a linker drops an archive
// member nobody references, registration and all. A program that runs
// conformance must link adit_core whole ($<LINK_LIBRARY:WHOLE_ARCHIVE,adit_core>)
// for every battery file to be kept; the built-in importer battery is also
// referenced from the runner. A kind without a battery shows up in the
// report as "no conformance battery for <kind> yet".
#pragma once

#include "core/conformance/report.h"

#include <adit/component.h>
#include <adit/error.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace adit::core::conformance {

// Makes a new object of the component under test (each call a fresh one).
using ComponentFactory = std::function<std::shared_ptr<Component>()>;

struct BatteryContext {
  std::string work_dir;                   // an empty folder the battery may write in
  std::vector<std::string> sample_files;  // valid input files given by the user (--sample)
};

using BatteryFunction = void (*)(const ComponentFactory& make, const BatteryContext& context,
                                 Report& report);

struct Battery {
  Kind kind;
  std::string name;
  BatteryFunction run;
};

struct BatteryRegistration {
  BatteryRegistration(Kind kind, std::string name, BatteryFunction run);
};

// Every registered battery for the kind, ordered by name.
std::vector<Battery> batteries_for(Kind kind);

// The component as its interface type; throws adit::Error if it is not one.
template <class T>
std::shared_ptr<T> make_as(const ComponentFactory& make) {
  std::shared_ptr<T> object = std::dynamic_pointer_cast<T>(make());
  if (!object) throw Error("the component does not implement the interface it was registered for");
  return object;
}

}  // namespace adit::core::conformance
