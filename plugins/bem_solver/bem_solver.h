// The "adit.solver.bem" component: direct collocation BEM for openings in an
// infinite, homogeneous, isotropic, linear elastic rock mass.
#pragma once

#include <adit/solver.h>

namespace adit::bem {

class BemSolver final : public Solver {
 public:
  std::string id() const override { return "adit.solver.bem"; }
  std::string name() const override { return "Boundary elements (elastic, infinite medium)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<Solution> solve(const SolveProblem& problem, const ParamValues& params,
                                  Progress& progress) const override;
};

}  // namespace adit::bem
