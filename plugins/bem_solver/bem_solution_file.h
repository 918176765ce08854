// The solution file of the BEM solver (StorableSolution::save and
// StorableSolver::restore): the input surfaces, elastic constants,
// evaluation settings, the twelve unit-case displacements and wall
// stresses, and the solve's figures, as CBOR with the number arrays as
// binary blobs (exact doubles, little-endian). The boundary mesh is rebuilt
// from the surfaces, which gives the same mesh the solve used. Not stored:
// the far field (set again by superposition) and the thread count.
#pragma once

#include "bem_solution.h"

#include <string>

namespace adit::bem {

inline constexpr const char* kSolutionFormat = "adit.solver.bem solution";
inline constexpr int kSolutionFormatVersion = 1;

// Throws adit::Error naming `path` when it cannot be written.
void write_solution_file(const std::string& path, const SolutionData& data);

// Throws adit::Error naming `path` and what is wrong: not this format, a
// newer version, truncated or damaged (sizes that do not agree).
SolutionData read_solution_file(const std::string& path);

}  // namespace adit::bem
