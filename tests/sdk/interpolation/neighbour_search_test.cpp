// The k-d tree's answers against brute force.
#include "interpolation_samples.h"
#include <adit/interpolation/neighbour_search.h>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace adit;
using adit::interpolation::Neighbour;
using adit::interpolation::NeighbourSearch;

namespace {
std::vector<Neighbour> brute_force(const std::vector<Vec3>& points, const Vec3& q) {
  std::vector<Neighbour> all;
  for (std::size_t i = 0; i < points.size(); ++i) all.push_back({i, dot(points[i] - q, points[i] - q)});
  std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.squared_distance != b.squared_distance ? a.squared_distance < b.squared_distance : a.index < b.index;
  });
  return all;
}
}  // namespace

TEST_CASE("k nearest and within-radius queries agree with brute force") {
  const std::vector<Vec3> points = test::scattered_points(2000);
  const NeighbourSearch search(points);
  for (const Vec3& q : test::scattered_points(50, {-0.2, -0.2, -0.2}, 1.4, 99)) {
    const std::vector<Neighbour> truth = brute_force(points, q);
    const std::vector<Neighbour> k = search.nearest(q, 17);
    REQUIRE(k.size() == 17);
    for (std::size_t i = 0; i < k.size(); ++i) CHECK(k[i].index == truth[i].index);
    CHECK(search.nearest_index(q) == truth[0].index);
    const double radius = 0.15;
    const std::vector<Neighbour> near = search.within(q, radius);
    const auto count = std::count_if(truth.begin(), truth.end(),
                                     [&](const Neighbour& n) { return n.squared_distance < radius * radius; });
    REQUIRE(static_cast<long>(near.size()) == count);
    for (std::size_t i = 0; i < near.size(); ++i) CHECK(near[i].index == truth[i].index);
  }
}

TEST_CASE("a neighbour search on few or no points answers what it has") {
  const NeighbourSearch empty({});
  CHECK(empty.nearest({0, 0, 0}, 3).empty());
  CHECK(empty.within({0, 0, 0}, 1.0).empty());
  const NeighbourSearch two({{0, 0, 0}, {1, 0, 0}});
  CHECK(two.nearest({0.9, 0, 0}, 5).size() == 2);
  CHECK(two.nearest_index({0.9, 0, 0}) == 1);
}
