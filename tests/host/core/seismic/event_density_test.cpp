// Event and energy density: totals equal the event count and energy for
// both methods (at a 6e6 m offset too), a hand-computed distribute case,
// the count method against a plain histogram, filters and refusals.
#include "core/seismic/event_density.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>

using namespace adit;
using namespace adit::core;
using namespace adit::core::seismic;

namespace {

GridSpec box(Vec3 origin, Vec3 size, std::array<int, 3> cells) {
  GridSpec spec;
  spec.origin = origin;
  spec.size = size;
  spec.cells = cells;
  return spec;
}

// n events uniformly in [lo, hi)^3 around `centre`, with time 0..n-1 s,
// magnitude -1..2 and energy 10^(1.5 M + 4.8) J.
PointSet random_events(std::size_t n, Vec3 centre, double lo, double hi, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> coordinate(lo, hi), magnitude(-1, 2);
  PointSet set;
  std::vector<double> time, mag, energy;
  for (std::size_t i = 0; i < n; ++i) {
    set.positions.push_back(
        centre + Vec3{coordinate(generator), coordinate(generator), coordinate(generator)});
    time.push_back(static_cast<double>(i));
    mag.push_back(magnitude(generator));
    energy.push_back(std::pow(10.0, 1.5 * mag.back() + 4.8));
  }
  set.attributes.set({"time", FieldKind::Scalar, "s", time});
  set.attributes.set({"magnitude", FieldKind::Scalar, "", mag});
  set.attributes.set({"energy", FieldKind::Scalar, "J", energy});
  return set;
}

double grid_total(const DensityResult& r) {
  const std::vector<double>& v = r.grid.fields.fields.at(0).values;
  return std::accumulate(v.begin(), v.end(), 0.0) * r.cell_volume;
}

DensityResult density(const PointSet& events, const GridSpec& spec, DensityMethod method,
                      DensityQuantity quantity = DensityQuantity::Events, EventFilter filter = {}) {
  SilentProgress progress;
  return event_density(events, spec, {method, quantity, filter}, progress);
}

}  // namespace

TEST_CASE(
    "density totals equal the number and energy of the events inside, both methods, near and far") {
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{484000, 6023000, -3600}}) {
    // Events from -20 to 120 m in a box of 0..100 m: some fall outside.
    const PointSet events = random_events(5000, offset, -20, 120, 11);
    const GridSpec spec = box(offset, {100, 100, 100}, {16, 12, 10});
    std::size_t inside = 0;
    double energy_inside = 0;
    const Field& energy = *events.attributes.find("energy");
    for (std::size_t i = 0; i < events.positions.size(); ++i) {
      const Vec3 d = events.positions[i] - offset;
      if (d.x >= 0 && d.x <= 100 && d.y >= 0 && d.y <= 100 && d.z >= 0 && d.z <= 100) {
        ++inside;
        energy_inside += energy.values[i];
      }
    }
    for (const DensityMethod method : {DensityMethod::Count, DensityMethod::Distribute}) {
      INFO("offset " << offset.x << ", method "
                     << (method == DensityMethod::Count ? "count" : "distribute"));
      const DensityResult n = density(events, spec, method);
      CHECK(n.inside == inside);
      CHECK(n.outside == 5000 - inside);
      CHECK(grid_total(n) == Approx(static_cast<double>(inside)).epsilon(1e-12));
      CHECK(n.grid.fields.fields[0].unit == "1/m^3");
      const DensityResult e = density(events, spec, method, DensityQuantity::Energy);
      CHECK(grid_total(e) == Approx(energy_inside).epsilon(1e-12));
      CHECK(e.total == Approx(energy_inside).epsilon(1e-12));
      CHECK(e.grid.name == "energy_density");
    }
  }
}

TEST_CASE("count: cell centres hold a plain histogram over the cell volume") {
  const PointSet events = random_events(3000, {10, 20, 30}, 0, 40, 5);
  const GridSpec spec = box({10, 20, 30}, {40, 40, 40}, {4, 5, 8});
  const DensityResult r = density(events, spec, DensityMethod::Count);
  REQUIRE(r.grid.dims == std::array<int, 3>{4, 5, 8});
  CHECK(r.grid.origin.x == 15.0);  // the first cell's centre
  CHECK(r.grid.origin.z == 32.5);
  CHECK(r.cell_volume == 10.0 * 8.0 * 5.0);
  std::vector<double> histogram(4 * 5 * 8, 0.0);
  for (const Vec3 p : events.positions) {
    const int i = std::min(3, static_cast<int>((p.x - 10) / 10)),
              j = std::min(4, static_cast<int>((p.y - 20) / 8)),
              k = std::min(7, static_cast<int>((p.z - 30) / 5));
    histogram[i + 4 * (j + 5 * k)] += 1;
  }
  const std::vector<double>& v = r.grid.fields.fields[0].values;
  for (std::size_t c = 0; c < histogram.size(); ++c)
    CHECK(v[c] * r.cell_volume == Approx(histogram[c]));
}

TEST_CASE("distribute: one event's inverse-distance shares by hand") {
  // One 2 x 2 x 2 m cell; the event at (0.5, 0.5, 0.5) from its corner.
  PointSet one;
  one.positions = {{0.5, 0.5, 0.5}};
  const DensityResult r =
      density(one, box({0, 0, 0}, {2, 2, 2}, {1, 1, 1}), DensityMethod::Distribute);
  REQUIRE(r.grid.dims == std::array<int, 3>{2, 2, 2});
  // Distances to the corners: sqrt(0.75) once, sqrt(2.75) three times,
  // sqrt(4.75) three times, sqrt(6.75) once.
  const double w0 = 1 / std::sqrt(0.75), w1 = 1 / std::sqrt(2.75), w2 = 1 / std::sqrt(4.75),
               w3 = 1 / std::sqrt(6.75);
  const double total = w0 + 3 * w1 + 3 * w2 + w3;
  const std::vector<double>& v = r.grid.fields.fields[0].values;
  const double volume = 8;
  CHECK(v[r.grid.index(0, 0, 0)] * volume == Approx(w0 / total));
  CHECK(v[r.grid.index(1, 0, 0)] * volume == Approx(w1 / total));
  CHECK(v[r.grid.index(0, 1, 1)] * volume == Approx(w2 / total));
  CHECK(v[r.grid.index(1, 1, 1)] * volume == Approx(w3 / total));
  CHECK(std::accumulate(v.begin(), v.end(), 0.0) * volume == Approx(1.0));

  one.positions = {{2, 0, 2}};  // on a vertex (the far faces are inside): all of it there
  const DensityResult on =
      density(one, box({0, 0, 0}, {2, 2, 2}, {1, 1, 1}), DensityMethod::Distribute);
  CHECK(on.grid.fields.fields[0].values[on.grid.index(1, 0, 1)] * volume == 1.0);
  CHECK(on.inside == 1);
}

TEST_CASE("time window and magnitude range leave events out, and are counted") {
  const PointSet events = random_events(1000, {0, 0, 0}, 0, 10, 3);
  const GridSpec spec = box({0, 0, 0}, {10, 10, 10}, {5, 5, 5});
  EventFilter filter;
  filter.from = 100;
  filter.to = 299;  // times are 0..999 s: 200 events
  const DensityResult window =
      density(events, spec, DensityMethod::Distribute, DensityQuantity::Events, filter);
  CHECK(window.inside == 200);
  CHECK(window.filtered == 800);
  CHECK(grid_total(window) == Approx(200.0));

  filter = {};
  filter.min_magnitude = 0.5;
  filter.max_magnitude = 1.5;
  const Field& m = *events.attributes.find("magnitude");
  const auto in_range = static_cast<std::size_t>(std::count_if(
      m.values.begin(), m.values.end(), [](double v) { return v >= 0.5 && v <= 1.5; }));
  const DensityResult range =
      density(events, spec, DensityMethod::Count, DensityQuantity::Events, filter);
  CHECK(range.inside == in_range);
  CHECK(range.filtered == 1000 - in_range);
  CHECK(grid_total(range) == Approx(static_cast<double>(in_range)));
}

TEST_CASE("the density refuses a flat grid and a filter on an attribute the events lack") {
  PointSet bare;
  bare.positions = {{1, 1, 1}};
  CHECK_THROWS_WITH(density(bare, box({0, 0, 0}, {10, 0, 10}, {2, 0, 2}), DensityMethod::Count),
                    Catch::Contains("axis y has size 0"));
  EventFilter filter;
  filter.from = 0;
  CHECK_THROWS_WITH(density(bare, box({0, 0, 0}, {10, 10, 10}, {2, 2, 2}), DensityMethod::Count,
                            DensityQuantity::Events, filter),
                    Catch::Contains("no 'time' attribute"));
  CHECK_THROWS_WITH(density(bare, box({0, 0, 0}, {10, 10, 10}, {2, 2, 2}), DensityMethod::Count,
                            DensityQuantity::Energy),
                    Catch::Contains("no 'energy' attribute"));
}

TEST_CASE("events with a NaN energy are left out of the energy density and counted") {
  PointSet events = random_events(100, {0, 0, 0}, 0, 10, 9);
  Field& energy = *events.attributes.find("energy");
  double expected = 0;
  for (std::size_t i = 0; i < energy.values.size(); ++i) {
    if (i % 10 == 0)
      energy.values[i] = std::nan("");
    else
      expected += energy.values[i];
  }
  const GridSpec spec = box({0, 0, 0}, {10, 10, 10}, {4, 4, 4});
  const DensityResult r = density(events, spec, DensityMethod::Distribute, DensityQuantity::Energy);
  CHECK(r.without_energy == 10);
  CHECK(r.inside == 90);
  CHECK(grid_total(r) == Approx(expected).epsilon(1e-12));
  energy.values[1] = -5;
  CHECK_THROWS_WITH(density(events, spec, DensityMethod::Count, DensityQuantity::Energy),
                    Catch::Contains("event #1 has a negative energy"));
}
