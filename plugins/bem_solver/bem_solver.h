// The "adit.solver.bem" component: direct collocation BEM for openings in an
// infinite, homogeneous, isotropic, linear elastic rock mass.
#pragma once

#include <adit/solution_store.h>

namespace adit::bem {

class BemSolver final : public StorableSolver {
 public:
  std::string id() const override { return "adit.solver.bem"; }
  std::string name() const override { return "Boundary elements (elastic, infinite medium)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<Solution> solve(const SolveProblem& problem, const ParamValues& params,
                                  Progress& progress) const override;
  // The solution BemSolution::save wrote (bem_solution_file.h).
  std::unique_ptr<Solution> restore(const std::string& path, const FieldStress& field, const ParamValues& params,
                                    Progress& progress) const override;
};

}  // namespace adit::bem
