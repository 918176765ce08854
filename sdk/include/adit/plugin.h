// What a plugin source includes. A plugin is one shared library:
//
//   #include <adit/plugin.h>
//   ADIT_PLUGIN("example.my-criterion", "My criterion", "1.0.0", "failure-criterion") {
//     registrar.add<MyCriterion>();
//   }
//
// Build it with adit_add_plugin() from the installed CMake package.
#pragma once

#include <adit/component.h>
#include <adit/dataset_importer.h>
#include <adit/export.h>
#include <adit/failure_criterion.h>
#include <adit/importer.h>
#include <adit/interpolator.h>
#include <adit/mesher.h>
#include <adit/plugin_info.h>
#include <adit/solver.h>
#include <adit/visualizer.h>

#include <type_traits>

namespace adit {

class ADIT_SDK_API Registrar {
 public:
  using Factory = Component* (*)();
  virtual ~Registrar() = default;
  virtual void add(Kind kind, Factory factory) = 0;

  template <class T>
  void add() {
    add(kind_of<T>(), []() -> Component* { return new T(); });
  }

 private:
  template <class T>
  static constexpr Kind kind_of() {
    if constexpr (std::is_base_of_v<Importer, T>) return Kind::Importer;
    else if constexpr (std::is_base_of_v<Mesher, T>) return Kind::Mesher;
    else if constexpr (std::is_base_of_v<Solver, T>) return Kind::Solver;
    else if constexpr (std::is_base_of_v<Interpolator, T>) return Kind::Interpolator;
    else if constexpr (std::is_base_of_v<Visualizer, T>) return Kind::Visualizer;
    else {
      static_assert(std::is_base_of_v<FailureCriterion, T>, "not an Adit component");
      return Kind::FailureCriterion;
    }
  }
};

}  // namespace adit

#define ADIT_PLUGIN_ENTRY_POINT "adit_plugin_register"
#define ADIT_PLUGIN_INFO_SYMBOL "adit_plugin_info"
#define ADIT_PLUGIN_SECTION ".adit_plugin"

// Declares the handshake record and the registration entry point; the braces
// that follow are the body of a function taking `adit::Registrar& registrar`.
#define ADIT_PLUGIN(ID, NAME, VERSION, KINDS)                                              \
  extern "C" ADIT_SDK_API __attribute__((used, section(ADIT_PLUGIN_SECTION)))              \
  const ::adit::PluginInfo adit_plugin_info = {                                             \
      {'A', 'D', 'I', 'T', 'P', 'L', 'G', '1'}, ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR, \
      ::adit::current_layout(), ID, NAME, VERSION, KINDS};                                  \
  static void adit_plugin_register_body(::adit::Registrar& registrar);                      \
  extern "C" ADIT_SDK_API void adit_plugin_register(::adit::Registrar& registrar) {         \
    adit_plugin_register_body(registrar);                                                   \
  }                                                                                         \
  static void adit_plugin_register_body(::adit::Registrar& registrar)
