#include "core/plugins/kind_names.h"

namespace adit::core {

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> kinds = {Kind::Importer,     Kind::Mesher,     Kind::Solver,
                                          Kind::Interpolator, Kind::Visualizer, Kind::FailureCriterion};
  return kinds;
}

}  // namespace adit::core
