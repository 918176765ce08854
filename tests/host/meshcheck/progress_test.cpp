// check_mesh with progress: it reports its stages, and a cancel during the
// intersection test (the long part) stops it with adit::Cancelled instead
// of running to the end.
#include "meshcheck/mesh_check.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

using namespace adit;
using namespace adit::core;

namespace {

// A wavy open sheet of 2 * n * n triangles: every triangle's box overlaps
// its neighbours', so the intersection test has about 10 candidates each.
TriangleSurface wavy_sheet(int n) {
  TriangleSurface s;
  s.name = "sheet";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      s.vertices.push_back({double(i), double(j), 0.3 * std::sin(0.2 * i + 0.1 * j)});
  auto node = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1)});
      s.triangles.push_back({node(i, j), node(i + 1, j + 1), node(i, j + 1)});
    }
  return s;
}

// Records the stages; cancels once the intersection stage has reported
// `cancel_after` times (never when negative).
class RecordingProgress final : public Progress {
 public:
  explicit RecordingProgress(int cancel_after) : cancel_after_(cancel_after) {}
  void report(double fraction, const std::string& stage) override {
    stages.push_back(stage);
    if (stage == "intersections") {
      intersection_fractions.push_back(fraction);
      if (cancel_after_ >= 0 && int(intersection_fractions.size()) > cancel_after_) cancel_ = true;
    }
  }
  bool cancelled() const override { return cancel_; }
  std::vector<std::string> stages;
  std::vector<double> intersection_fractions;

 private:
  int cancel_after_;
  std::atomic<bool> cancel_{false};
};

}  // namespace

TEST_CASE("check_mesh reports its stages and the intersection test's fraction",
          "[meshcheck][progress]") {
  const std::vector<TriangleSurface> surfaces{wavy_sheet(120)};  // 28800 triangles
  RecordingProgress progress(-1);
  const MeshCheckReport report = check_mesh(surfaces, {}, progress);
  CHECK(report.intersecting_pair_count == 0);
  CHECK(report.triangle_count == 28800);
  auto has = [&](const std::string& stage) {
    return std::find(progress.stages.begin(), progress.stages.end(), stage) !=
           progress.stages.end();
  };
  CHECK(has("triangle shapes"));
  CHECK(has("edges"));
  CHECK(has("duplicate nodes"));
  // Several reports, rising, inside [0, 1).
  REQUIRE(progress.intersection_fractions.size() >= 5);
  for (std::size_t i = 1; i < progress.intersection_fractions.size(); ++i)
    CHECK(progress.intersection_fractions[i] > progress.intersection_fractions[i - 1]);
  CHECK(progress.intersection_fractions.front() >= 0.0);
  CHECK(progress.intersection_fractions.back() < 1.0);
  // The same report as without progress.
  CHECK(check_mesh(surfaces).open_edge_count == report.open_edge_count);
}

TEST_CASE("a cancel during the intersection test stops check_mesh", "[meshcheck][progress]") {
  const std::vector<TriangleSurface> surfaces{wavy_sheet(120)};
  RecordingProgress progress(2);
  CHECK_THROWS_AS(check_mesh(surfaces, {}, progress), Cancelled);
  // It stopped soon after the cancel: well before the end of the stage.
  REQUIRE(!progress.intersection_fractions.empty());
  CHECK(progress.intersection_fractions.back() < 0.5);
}
