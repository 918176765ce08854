// One plugin object held by the host: every call into it goes through the
// plugin boundary (plugin_boundary.h), and the library its code lives in
// stays loaded until the object is gone. The proxies of guarded_components.h
// are built on it; nothing else in the host holds a plugin object.
//
//   Guarded<Solver> solver(std::move(raw), PluginLink{"adit.solver.bem", library});
//   auto stats = solver.call("parameters", [&](const Solver& s) { return s.parameters(); });
#pragma once

#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_call_marker.h"

#include <memory>
#include <string>
#include <utility>

namespace adit::core {

class LoadedLibrary;

// Which component an object came from and the library that made it.
struct PluginLink {
  std::string component_id;               // what errors name
  std::shared_ptr<LoadedLibrary> library;  // null only for host-made test objects
};

template <class T>
class Guarded {
 public:
  Guarded(std::unique_ptr<T> object, PluginLink link) : link_(std::move(link)), object_(std::move(object)) {}
  // The object's destructor is plugin code: run it while the library is
  // surely loaded, whatever the member order.
  ~Guarded() { object_.reset(); }
  Guarded(const Guarded&) = delete;
  Guarded& operator=(const Guarded&) = delete;

  const PluginLink& link() const { return link_; }
  const std::string& component_id() const { return link_.component_id; }

  // f(T&) through the boundary: plugin exceptions come back host-made, and
  // a crash or hang meanwhile is reported as in `method` of this component
  // (plugin_call_marker.h). `method` must be a string literal.
  template <class F>
  decltype(auto) call(const char* method, F&& f) const {
    PluginCallMark mark(link_, method);
    return call_plugin(link_.component_id, [&]() -> decltype(auto) { return std::forward<F>(f)(*object_); });
  }

 private:
  PluginLink link_;
  std::unique_ptr<T> object_;
};

}  // namespace adit::core
