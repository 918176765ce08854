#include "core/plugins/kind_names.h"

namespace adit::core {

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> kinds = {Kind::Importer,     Kind::Mesher,     Kind::Solver,
                                          Kind::Interpolator, Kind::Visualizer, Kind::FailureCriterion};
  return kinds;
}

std::optional<Kind> kind_from_name(const std::string& name) {
  for (Kind kind : all_kinds())
    if (name == kind_name(kind)) return kind;
  return std::nullopt;
}

}  // namespace adit::core
