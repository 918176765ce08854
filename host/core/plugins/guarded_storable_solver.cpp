#include "core/plugins/guarded_storable_solver.h"

#include "core/plugins/guarded_results.h"

#include <adit/error.h>

#include <utility>

namespace adit::core {

std::unique_ptr<Solution> GuardedStorableSolver::solve(const SolveProblem& problem,
                                                       const ParamValues& params,
                                                       Progress& progress) const {
  std::unique_ptr<Solution> solution = object_.call(
      "solve", [&](const StorableSolver& s) { return s.solve(problem, params, progress); });
  if (!solution) throw Error("solver '" + object_.component_id() + "' returned no solution");
  return guard_solution(std::move(solution), object_.link());
}

std::unique_ptr<Solution> GuardedStorableSolver::restore(const std::string& path,
                                                         const FieldStress& field,
                                                         const ParamValues& params,
                                                         Progress& progress) const {
  std::unique_ptr<Solution> solution = object_.call(
      "restore", [&](const StorableSolver& s) { return s.restore(path, field, params, progress); });
  if (!solution)
    throw Error("solver '" + object_.component_id() + "' restored no solution from " + path);
  return guard_solution(std::move(solution), object_.link());
}

}  // namespace adit::core
