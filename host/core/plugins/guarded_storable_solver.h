// The proxy of a StorableSolver (SDK 2.2): solve() as GuardedSolver's, and
// restore() through the plugin boundary, its solution wrapped like a solved
// one (guarded_results.h). The registry hands it out for such solvers, so
// the host finds the interface by dynamic_cast on what create<Solver> gives.
#pragma once

#include "core/plugins/guarded_components.h"

#include <adit/solution_store.h>

#include <memory>
#include <string>

namespace adit::core {

class GuardedStorableSolver final : public GuardedComponent<StorableSolver> {
 public:
  using GuardedComponent::GuardedComponent;
  std::unique_ptr<Solution> solve(const SolveProblem& problem, const ParamValues& params,
                                  Progress& progress) const override;
  std::unique_ptr<Solution> restore(const std::string& path, const FieldStress& field,
                                    const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::core
