// bench_density [CATALOGUE.csv]: times the density grids on 128^3 cells for
// the ToC2ME catalogue (read by the catalogue importer's reader) and for
// 100,000 synthetic events, and checks that sum(density) * cell volume is
// the number (or energy) of the events inside.
#include "catalogue_reader.h"
#include "core/seismic/event_density.h"

#include <adit/viz/file_bytes.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numeric>
#include <random>

using namespace adit;
using namespace adit::core::seismic;

namespace {

const char* const kToc2me = "/work/shared/data/seismic/ToC2ME-Eaton2018/Catalog_Eaton2018_SRL.csv";

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// The events' bounding box grown by 1% on each side, in 128^3 cells.
core::GridSpec box_around(const PointSet& events, int cells) {
  Vec3 lo = events.positions.front(), hi = lo;
  for (const Vec3& p : events.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 margin = 0.01 * (hi - lo);
  core::GridSpec spec;
  spec.origin = lo - margin;
  spec.size = (hi - lo) + 2.0 * margin;
  spec.cells = {cells, cells, cells};
  return spec;
}

void run(const char* label, const PointSet& events, int cells) {
  const core::GridSpec spec = box_around(events, cells);
  for (const DensityQuantity quantity : {DensityQuantity::Events, DensityQuantity::Energy}) {
    for (const DensityMethod method : {DensityMethod::Count, DensityMethod::Distribute}) {
      SilentProgress progress;
      const auto start = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      const DensityResult r = event_density(events, spec, {method, quantity, {}}, progress);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double cpu = cpu_seconds() - cpu0;
      const std::vector<double>& v = r.grid.fields.fields.at(0).values;
      const double total = std::accumulate(v.begin(), v.end(), 0.0) * r.cell_volume;
      std::printf("%-22s %8zu  %-10s %-6s %4d^3  %8.3f s  %8.3f s  %14.6g  %14.6g  %9.1e\n", label,
                  events.positions.size(), method == DensityMethod::Count ? "count" : "distribute",
                  quantity == DensityQuantity::Events ? "events" : "energy", cells, wall, cpu,
                  r.total, total, std::abs(total - r.total) / r.total);
    }
  }
}

PointSet synthetic(std::size_t n) {
  std::mt19937_64 generator(42);
  std::normal_distribution<double> around(0.0, 150.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PointSet set;
  std::vector<double> magnitude(n), energy(n);
  for (std::size_t i = 0; i < n; ++i) {
    set.positions.push_back(
        {484000 + around(generator), 6023000 + around(generator), -3600 + around(generator)});
    magnitude[i] = -2.0 - std::log10(1.0 - unit(generator));  // Gutenberg-Richter, b = 1
    energy[i] = std::pow(10.0, 1.5 * magnitude[i] + 4.8);
  }
  set.attributes.set({"magnitude", FieldKind::Scalar, "", magnitude});
  set.attributes.set({"energy", FieldKind::Scalar, "J", energy});
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : kToc2me;
  std::printf("%-22s %8s  %-10s %-6s %6s  %10s  %10s  %14s  %14s  %9s\n", "events", "count",
              "method", "of", "grid", "wall", "cpu", "inside", "sum x volume", "rel_diff");
  try {
    const std::string bytes = viz::read_file_bytes(path);
    catalogue::CatalogueOptions options;
    options.energy_from_magnitude = true;  // ToC2ME lists magnitudes only
    SilentProgress progress;
    const auto start = std::chrono::steady_clock::now();
    const ImportedData data = catalogue::read_catalogue(path, bytes, options, progress);
    const double read_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run("ToC2ME catalogue", data.point_sets.at(0), 128);
    std::printf("(reading the catalogue: %.3f s for %zu events)\n", read_s,
                data.point_sets.at(0).positions.size());
  } catch (const Error& e) {
    std::printf("ToC2ME catalogue skipped: %s\n", e.what());
  }
  run("synthetic", synthetic(100'000), 128);
  return 0;
}
