// The BEM solution kept on disk (SDK 2.2 StorableSolution / StorableSolver):
// a restored solution answers exactly as the solved one, follows a new far
// field by superposition to the closed-form sphere solution, and a file
// that is truncated, damaged or of another format is refused by name.
#include "analytic_solutions.h"
#include "bem_solution.h"
#include "bem_solution_file.h"
#include "bem_solver.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace adit::bem::test {
namespace {

namespace fs = std::filesystem;
constexpr double kRadius = 5.0, kE = 40000.0, kNu = 0.25;

// One folder per test case: CTest runs them in parallel.
fs::path temp_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("adit-bem-file-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::unique_ptr<Solution> restore(const std::string& path, const FieldStress& field) {
  SilentProgress progress;
  return BemSolver().restore(path, field, {}, progress);
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST_CASE("bem solution file: restored answers as solved, and follows a new far field") {
  const fs::path dir = temp_folder("roundtrip");
  const FieldStress first = constant_field_from_tension({0, 0, -10, 0, 0, 0});
  const FieldStress second = constant_field_from_tension({-4, -7, -3, 1.5, 0, -0.5});
  // Off the origin at mine scale, so the stored origin and vertices matter.
  const Vec3 centre{5.0e5, 7.0e6, -800};
  auto solved = run_solver({icosphere(kRadius, 2, centre)}, first, {kE, kNu});
  const std::string path = (dir / "solution.bin").string();
  SilentProgress progress;
  dynamic_cast<const StorableSolution&>(*solved).save(path, progress);

  auto restored = restore(path, second);
  solved->set_field_stress(second);
  const std::vector<Vec3> points = shell_points(1.5 * kRadius, 30, centre);
  const std::vector<PointResult> a = solved->evaluate(points, progress),
                                 b = restored->evaluate(points, progress);
  for (std::size_t p = 0; p < points.size(); ++p)
    for (int c = 0; c < 6; ++c) REQUIRE(b[p].stress[c] == a[p].stress[c]);
  const auto wall_a = solved->wall_results(), wall_b = restored->wall_results();
  REQUIRE(wall_b.size() == 1);
  CHECK(wall_b[0].vertices.size() == wall_a[0].vertices.size());
  CHECK(wall_b[0].point_fields.find("sigma1")->values ==
        wall_a[0].point_fields.find("sigma1")->values);
  CHECK(wall_b[0].cell_fields.find("stress")->values ==
        wall_a[0].cell_fields.find("stress")->values);
  CHECK(restored->stats().nodes == solved->stats().nodes);
  CHECK(restored->stats().method == solved->stats().method);

  // Independent truth: the superposed far field against Southwell & Gough.
  const Sym tension = {-4, -7, -3, 1.5, 0, -0.5};
  auto exact = [&](Vec3 x) { return sphere_general(kRadius, tension, kE, kNu, x - centre); };
  const ErrorSummary e = interior_error(*restored, points, exact, 10.0);
  CHECK(e.max_stress < 0.02);
  fs::remove_all(dir);
}

TEST_CASE("bem solution file: truncated, damaged or foreign files are refused naming the file") {
  const fs::path dir = temp_folder("refused");
  const FieldStress field = constant_field_from_tension({0, 0, -10, 0, 0, 0});
  auto solved = run_solver({icosphere(kRadius, 1)}, field, {kE, kNu});
  const fs::path path = dir / "solution.bin";
  SilentProgress progress;
  dynamic_cast<const StorableSolution&>(*solved).save(path.string(), progress);
  const std::string bytes = read_bytes(path);
  REQUIRE(bytes.size() > 1000);
  using Catch::Matchers::Contains;

  write_bytes(path, bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_WITH(restore(path.string(), field),
                    Contains(path.string()) && Contains("truncated"));

  write_bytes(path, "{\"format\": \"something else\"}");
  CHECK_THROWS_WITH(restore(path.string(), field), Contains(path.string()));

  // A displacement blob one double short: the sizes no longer agree.
  SolutionData data = dynamic_cast<const BemSolution&>(*solved).data();
  data.displacements.values.pop_back();
  write_solution_file(path.string(), data);
  CHECK_THROWS_WITH(restore(path.string(), field), Contains("'displacements' holds"));

  CHECK_THROWS_WITH(restore((dir / "absent.bin").string(), field), Contains("absent.bin"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace adit::bem::test
