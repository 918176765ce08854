// The base of everything a plugin provides: an importer, a mesher, a solver,
// an interpolator, a visualizer or a failure criterion.
#pragma once

#include <adit/export.h>
#include <adit/parameters.h>

#include <string>
#include <vector>

namespace adit {

enum class Kind { Importer, Mesher, Solver, Interpolator, Visualizer, FailureCriterion };

inline const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Importer: return "importer";
    case Kind::Mesher: return "mesher";
    case Kind::Solver: return "solver";
    case Kind::Interpolator: return "interpolator";
    case Kind::Visualizer: return "visualizer";
    case Kind::FailureCriterion: return "failure-criterion";
  }
  return "unknown";
}

class ADIT_SDK_API Component {
 public:
  virtual ~Component() = default;
  // Stable and unique across plugins; what --plugin and model files name.
  virtual std::string id() const = 0;
  virtual std::string name() const = 0;
  virtual std::string description() const { return {}; }
  virtual std::vector<ParamDesc> parameters() const { return {}; }
};

}  // namespace adit
