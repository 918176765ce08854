// The checks every interpolator runs on its input: sizes, finite numbers,
// duplicates named by index, the local frame and the data's spacing.
#include "interpolation_samples.h"
#include <adit/interpolation/rbf_model.h>
#include <adit/interpolation/scattered_data.h>

#include <catch2/catch.hpp>

#include <limits>

using namespace adit;
using adit::interpolation::prepare_data;

TEST_CASE("scattered data with a duplicate is refused naming both points, their place and values") {
  std::vector<Vec3> points = test::scattered_points(30, {500000, 6900000, 0}, 100.0);
  std::vector<double> values(points.size(), 1.0);
  points[17] = points[3] + Vec3{0, 1e-8, 0};  // closer than 1e-9 of the extent
  values[17] = 2.0;
  SilentProgress progress;
  CHECK_THROWS_WITH(prepare_data("interp", points, values, 1, progress),
                    Catch::StartsWith("interp: points 3 and 17 coincide at (") &&
                        Catch::Contains("values 1 and 2"));
}

TEST_CASE("scattered data: sizes, counts and non-finite numbers are refused with the point named") {
  SilentProgress progress;
  const std::vector<Vec3> points = test::scattered_points(10);
  CHECK_THROWS_WITH(prepare_data("i", points, std::vector<double>(9), 1, progress),
                    Catch::Contains("10 points but 9 values"));
  CHECK_THROWS_WITH(prepare_data("i", points, std::vector<double>(10), 11, progress),
                    Catch::Contains("at least 11 points"));
  std::vector<double> values(10, 0.0);
  values[6] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(prepare_data("i", points, values, 1, progress), Catch::Contains("value at point 6"));
  std::vector<Vec3> bad = points;
  bad[2].z = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(prepare_data("i", bad, std::vector<double>(10), 1, progress), Catch::Contains("point 2 has"));
}

TEST_CASE("scattered data is moved to a local frame at its box centre, spacing is the mean nearest distance") {
  const std::vector<Vec3> points = {{1000, 2000, 3000}, {1002, 2000, 3000}, {1000, 2004, 3000}, {1002, 2004, 3006}};
  SilentProgress progress;
  const auto data = prepare_data("i", points, {1, 2, 3, 4}, 1, progress);
  CHECK(data.centre == Vec3{1001, 2002, 3003});
  CHECK(data.points()[0] == Vec3{-1, -2, -3});
  // nearest distances: 2, 2, 4, sqrt(4 + 36) -> mean
  CHECK(interpolation::mean_nearest_spacing(*data.search) == Approx((2 + 2 + 4 + std::sqrt(40.0)) / 4));
}

TEST_CASE("an RBF model on coplanar nodes keeps a constant term and still interpolates") {
  std::vector<Vec3> nodes;
  std::vector<double> values;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      nodes.push_back({double(i), double(j), 2.0});
      values.push_back(i * j + 1.0);
    }
  const auto m = interpolation::RbfModel::fit(interpolation::RbfKernel::Multiquadric, 1.0, nodes, values, "plane");
  for (std::size_t i = 0; i < nodes.size(); ++i) CHECK(m.value(nodes[i]) == Approx(values[i]).margin(1e-10));
}
