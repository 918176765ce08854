// The result of one boundary-element solve: the responses to the twelve
// unit far fields, combined for the current far field on demand.
#pragma once

#include "boundary_mesh.h"
#include "compressed_system.h"
#include "field_evaluator.h"
#include "wall_stress.h"

#include <adit/solution_store.h>

#include <vector>

namespace adit::bem {

struct SolutionData {
  std::vector<TriangleSurface> surfaces;  // input geometry (names, layers, vertices, triangles)
  BoundaryMesh mesh;
  ElasticConstants elastic;
  EvaluationSettings evaluation;
  BasisDisplacements displacements;
  WallBasis wall;
  SolveStats stats;
  CompressedFigures compressed;  // when the compressed solver ran
  int threads = 1;
};

class BemSolution final : public StorableSolution {
 public:
  BemSolution(SolutionData data, const FieldStress& field);

  void set_field_stress(const FieldStress& field) override;
  std::vector<TriangleSurface> wall_results() const override;
  std::vector<PointResult> evaluate(const std::vector<Vec3>& points, Progress& progress) const override;
  SolveStats stats() const override { return data_.stats; }
  // bem_solution_file.h
  void save(const std::string& path, Progress& progress) const override;
  // For benchmarks and tests of this plugin.
  const SolutionData& data() const { return data_; }

 private:
  SolutionData data_;
  FieldStress field_;
  CurrentBoundaryState state_;
};

}  // namespace adit::bem
