// SDK 2.2: solutions that can be kept on disk and read back, so the host
// keeps a solved model's results next to it (MODEL.results/) and evaluates
// any point again without a new solve. A solver opts in by deriving from
// StorableSolver and returning StorableSolution objects; the host finds both
// by dynamic_cast. Solvers of SDK 2.1 and older still load and run; their
// results are simply not kept.
//
// The host decides when a kept solution is current (a fingerprint of the
// meshes, material, solver, parameters and plugin version); the solver only
// writes and reads its own file. Far fields are not part of the file: the
// restored solution is set to the field it is given, by superposition.
#pragma once

#include <adit/progress.h>
#include <adit/solver.h>

#include <memory>
#include <string>

namespace adit {

class ADIT_SDK_API StorableSolution : public Solution {
 public:
  // Writes what evaluate(), wall_results(), stats() and set_field_stress()
  // need into the new file `path`. Throws adit::Error naming the path when
  // it cannot be written.
  virtual void save(const std::string& path, Progress& progress) const = 0;
};

class ADIT_SDK_API StorableSolver : public Solver {
 public:
  // The solution save() wrote to `path`, following far field `field`.
  // `params` are this run's parameters: only those that leave the results
  // unchanged (worker threads) may differ from the solve's, because the host
  // re-solves when any other differs. Throws adit::Error naming the path and
  // what is wrong (another format, a truncated or damaged file), never
  // returns a partial solution.
  virtual std::unique_ptr<Solution> restore(const std::string& path, const FieldStress& field,
                                            const ParamValues& params,
                                            Progress& progress) const = 0;
};

}  // namespace adit
