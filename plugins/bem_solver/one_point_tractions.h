// The traction kernel of the one-point rule for many pairs at once. Most
// entries of a strip come from elements far enough for that rule, and its
// square root and divisions, done a fixed group of lanes at a time,
// vectorise. The expressions are kelvin_t()'s, so every value keeps its bits.
#pragma once

#include "kelvin_kernels.h"

#include <cstddef>
#include <vector>

namespace adit::bem {

class OnePointTractions {
 public:
  void clear() { queued_ = 0; }
  // Queues T(r, n) (r = y - x, n the normal at y); returns its slot.
  std::size_t add(Vec3 r, Vec3 n);
  // Evaluates every queued pair.
  void evaluate(const ElasticConstants& c);
  // The 9 values of slot k, row-major as Mat3.
  const double* slot(std::size_t k) const { return t_.data() + 9 * k; }

 private:
  std::size_t queued_ = 0;
  std::vector<double> r_, n_;  // 3 per slot
  std::vector<double> t_;      // 9 per slot
};

}  // namespace adit::bem
