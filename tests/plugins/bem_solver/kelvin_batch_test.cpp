// The batched Kelvin kernels against kelvin_t() and kelvin_u() pair by
// pair: the strips of H and the loads' near field take their fixed-rule
// values from them, and those must not change by a single bit from what
// the dense assembly computes for the same pair.
#include "kelvin_batch.h"

#include <catch2/catch.hpp>

#include <random>

namespace adit::bem {
namespace {

TEST_CASE("batched Kelvin kernels equal kelvin_t and kelvin_u to the last bit") {
  const ElasticConstants elastic(60e3, 0.27);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0), unit(-1.0, 1.0);
  KelvinBatch batch;
  // Counts around the lane width, so full and partial groups both occur,
  // and further rounds to check clear() and reuse.
  for (std::size_t count : {1u, 7u, 8u, 9u, 100u, 3u}) {
    batch.clear();
    std::vector<Vec3> r(count), n(count);
    for (std::size_t k = 0; k < count; ++k) {
      r[k] = {coordinate(random), coordinate(random), coordinate(random)};
      n[k] = normalized(Vec3{unit(random), unit(random), unit(random)});
      CHECK(batch.add(r[k], n[k]) == k);
    }
    REQUIRE(batch.size() == count);
    batch.evaluate_tractions(elastic);
    for (std::size_t k = 0; k < count; ++k) {
      Mat3 T;
      kelvin_t(elastic, r[k], n[k], T);
      for (int m = 0; m < 9; ++m) REQUIRE(batch.slot(k)[m] == T[m]);
    }
    batch.evaluate_displacements(elastic);
    for (std::size_t k = 0; k < count; ++k) {
      Mat3 U;
      kelvin_u(elastic, r[k], U);
      for (int m = 0; m < 9; ++m) REQUIRE(batch.slot(k)[m] == U[m]);
    }
  }
}

}  // namespace
}  // namespace adit::bem
