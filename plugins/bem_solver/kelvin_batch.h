// Kelvin kernels for many pairs of points at once. Most of a strip of H
// and of the loads' near field comes from elements integrated by a fixed
// rule, and the kernels' square roots and divisions, done a fixed group of
// lanes at a time, vectorise. The expressions are kelvin_t()'s and
// kelvin_u()'s, so every value keeps its bits.
#pragma once

#include "kelvin_kernels.h"

#include <cstddef>
#include <vector>

namespace adit::bem {

class KelvinBatch {
 public:
  void clear() { queued_ = 0; }
  std::size_t size() const { return queued_; }
  // Queues the pair r = y - x with the normal n at y (the displacement
  // kernel ignores it); returns its slot.
  std::size_t add(Vec3 r, Vec3 n);
  // T(r, n) or U(r) of every queued pair.
  void evaluate_tractions(const ElasticConstants& c);
  void evaluate_displacements(const ElasticConstants& c);
  // The 9 values of slot k, row-major as Mat3.
  const double* slot(std::size_t k) const { return values_.data() + 9 * k; }

 private:
  template <class Lanes>
  void evaluate(const ElasticConstants& c);

  std::size_t queued_ = 0;
  std::vector<double> r_, n_;   // 3 per slot
  std::vector<double> values_;  // 9 per slot
};

}  // namespace adit::bem
