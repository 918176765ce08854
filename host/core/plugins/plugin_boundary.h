// The boundary between host and plugin code. Whatever plugin code throws is
// caught here and rethrown as a host-made adit::Error (or Cancelled) whose
// message is copied out, so no exception object made by a plugin outlives the
// call, and a non-Adit exception is named after the component. Running out
// of memory (a refusal or std::bad_alloc) stays NotEnoughMemory.
//
//   ImportedData data = call_plugin(entry.id, [&] { return importer->read(path, params, progress); });
#pragma once

#include <adit/error.h>

#include <exception>
#include <new>
#include <string>
#include <utility>

namespace adit::core {

template <class F>
decltype(auto) call_plugin(const std::string& component_id, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const Cancelled&) {
    throw Cancelled();
  } catch (const NotEnoughMemory& e) {
    throw NotEnoughMemory(std::string(e.what()));
  } catch (const std::bad_alloc&) {
    throw NotEnoughMemory("'" + component_id + "' ran out of memory (std::bad_alloc)");
  } catch (const Error& e) {
    throw Error(std::string(e.what()));
  } catch (const std::exception& e) {
    throw Error("'" + component_id + "' failed: " + std::string(e.what()));
  } catch (...) {
    throw Error("'" + component_id + "' failed with an unknown exception");
  }
}

}  // namespace adit::core
