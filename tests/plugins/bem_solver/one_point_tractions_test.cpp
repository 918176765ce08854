// The batched one-point traction kernel against kelvin_t() pair by pair:
// the strips of H take their far entries from it, and they must not change
// by a single bit from what the dense assembly computes for the same pair.
#include "one_point_tractions.h"

#include <catch2/catch.hpp>

#include <random>

namespace adit::bem {
namespace {

TEST_CASE("batched one-point tractions equal kelvin_t to the last bit") {
  const ElasticConstants elastic(60e3, 0.27);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0), unit(-1.0, 1.0);
  OnePointTractions batch;
  // Counts around the lane width, so full and partial groups both occur,
  // and a second round to check clear() and reuse.
  for (std::size_t count : {1u, 7u, 8u, 9u, 100u, 3u}) {
    batch.clear();
    std::vector<Vec3> r(count), n(count);
    for (std::size_t k = 0; k < count; ++k) {
      r[k] = {coordinate(random), coordinate(random), coordinate(random)};
      n[k] = normalized(Vec3{unit(random), unit(random), unit(random)});
      CHECK(batch.add(r[k], n[k]) == k);
    }
    batch.evaluate(elastic);
    for (std::size_t k = 0; k < count; ++k) {
      Mat3 T;
      kelvin_t(elastic, r[k], n[k], T);
      for (int m = 0; m < 9; ++m) REQUIRE(batch.slot(k)[m] == T[m]);
    }
  }
}

}  // namespace
}  // namespace adit::bem
