// The grid memory estimate refuses, before any solve, grids that would not
// fit, and lets through what does.
#include "core/analysis/result_memory.h"

#include <adit/error.h>
#include <adit/machine_memory.h>

#include <catch2/catch.hpp>

namespace {

adit::Grid3D lattice(const std::string& name, int points_per_axis) {
  adit::Grid3D grid;
  grid.name = name;
  grid.dims = {points_per_axis, points_per_axis, points_per_axis};
  return grid;
}

}  // namespace

TEST_CASE("grid memory is the points of every grid times the measured bytes per point") {
  const std::vector<adit::Grid3D> grids = {lattice("a", 10), lattice("b", 20)};
  CHECK(adit::core::grid_memory_bytes(grids) ==
        Approx((1000.0 + 8000.0) * adit::core::kGridBytesPerPoint));
  CHECK(adit::core::grid_memory_bytes({}) == 0.0);
}

TEST_CASE("grids that fit pass and grids that do not are refused naming the largest") {
  using adit::core::check_grid_memory;
  const std::vector<adit::Grid3D> grids = {lattice("plan", 50), lattice("box", 900)};
  const std::size_t gigabyte = 1000u * 1000u * 1000u;
  // 900^3 points at 512 bytes: 373 GB; 24 GB are far too few.
  try {
    check_grid_memory(grids, 24 * gigabyte);
    FAIL("not refused");
  } catch (const adit::NotEnoughMemory& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("373.3 GB") &&
                            Catch::Contains("grid 'box' with 900 x 900 x 900 points") &&
                            Catch::Contains("24.0 GB available") &&
                            Catch::Contains("3x fewer cells"));
  }
  // The same grids fit a machine with 500 GB, and unknown memory refuses nothing.
  CHECK_NOTHROW(check_grid_memory(grids, 500 * gigabyte));
  CHECK_NOTHROW(check_grid_memory(grids, 0));
  // The 90% line: exactly at it passes, just above is refused.
  const std::vector<adit::Grid3D> small = {lattice("g", 100)};
  const double need = adit::core::grid_memory_bytes(small);
  CHECK_NOTHROW(check_grid_memory(small, std::size_t(need / 0.9) + 1));
  CHECK_THROWS_AS(check_grid_memory(small, std::size_t(need / 0.9) - 1000), adit::NotEnoughMemory);
}

TEST_CASE("the available memory of this machine is read") {
  CHECK(adit::available_memory_bytes() > 100u * 1000u * 1000u);
}
