#include <adit/viz/axes.h>

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using namespace adit;

namespace {
Axes axes(WorldDirection x, WorldDirection y, WorldDirection z) { return Axes{{x, y, z}}; }
using D = WorldDirection;
}  // namespace

TEST_CASE("default axes are east, north, up and map identically", "[axes]") {
  Axes enu;
  CHECK(enu.xyz[0] == D::East);
  CHECK(enu.xyz[1] == D::North);
  CHECK(enu.xyz[2] == D::Up);
  CHECK(is_valid(enu));
  CHECK(is_right_handed(enu));
  CHECK(to_enu(enu, {1, 2, 3}) == Vec3{1, 2, 3});
}

TEST_CASE("a file with x=north, y=east, z=down comes into an ENU model right", "[axes]") {
  const Axes file = axes(D::North, D::East, D::Down);
  const Axes model;
  // A point 10 m north, 20 m east, 5 m deep.
  const Vec3 p = file_to_model(file, model, {10, 20, 5});
  CHECK(p == Vec3{20, 10, -5});
  CHECK(model_to_file(file, model, p) == Vec3{10, 20, 5});
  // North x east = down: also right-handed, so no winding flip.
  CHECK(is_right_handed(file));
  CHECK_FALSE(mapping_mirrors(file, model));
}

TEST_CASE("mapping between frames of different handedness mirrors", "[axes]") {
  const Axes left = axes(D::East, D::North, D::Down);
  CHECK(is_valid(left));
  CHECK_FALSE(is_right_handed(left));
  CHECK(mapping_mirrors(left, Axes{}));
  CHECK(file_to_model(left, Axes{}, {1, 2, 3}) == Vec3{1, 2, -3});
}

TEST_CASE("every valid frame round-trips through ENU", "[axes]") {
  const D all[6] = {D::East, D::North, D::Up, D::West, D::South, D::Down};
  int valid = 0;
  for (D x : all)
    for (D y : all)
      for (D z : all) {
        const Axes a = axes(x, y, z);
        if (!is_valid(a)) continue;
        ++valid;
        const Vec3 p{1.5, -2.25, 7.0};
        CHECK(from_enu(a, to_enu(a, p)) == p);
        const VerticalAxis v = vertical_axis(a);
        const Vec3 up_in_model = from_enu(a, {0, 0, 1});
        const double c[3] = {up_in_model.x, up_in_model.y, up_in_model.z};
        CHECK(c[v.index] == v.sign);
      }
  CHECK(valid == 48);  // 3! axis orders times 2^3 signs
}

TEST_CASE("invalid axes are refused", "[axes]") {
  const Axes twice = axes(D::East, D::West, D::Up);
  CHECK_FALSE(is_valid(twice));
  CHECK_THROWS_AS(to_enu(twice, {1, 0, 0}), Error);
}

TEST_CASE("direction names parse case-insensitively", "[axes]") {
  CHECK(parse_direction("North") == D::North);
  CHECK(parse_direction("down") == D::Down);
  CHECK_FALSE(parse_direction("northeast").has_value());
  CHECK(std::string(direction_name(D::South)) == "south");
}

// [SECTION] File axis mappings (the importers' `axes` text and --file-axes)

namespace {
std::vector<FileAxisMapping> all_mappings() {
  std::vector<FileAxisMapping> out;
  const std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& order : orders)
    for (int signs = 0; signs < 8; ++signs)
      out.push_back({order, {signs & 1 ? -1 : 1, signs & 2 ? -1 : 1, signs & 4 ? -1 : 1}});
  return out;
}
}  // namespace

TEST_CASE("a file axis mapping text reads as the importers take it", "[axes]") {
  // A file with x = north, y = east, z = down into an east-north-up model.
  const FileAxisMapping m = parse_file_axis_mapping("y x -z");
  CHECK(to_model(m, {10, 20, 5}) == Vec3{20, 10, -5});
  CHECK(to_file(m, {20, 10, -5}) == Vec3{10, 20, 5});
  CHECK(parse_file_axis_mapping("y,x,-z") == m);
  CHECK(parse_file_axis_mapping("+Y -X z") == FileAxisMapping{{1, 0, 2}, {1, -1, 1}});
  CHECK(is_identity(parse_file_axis_mapping("x y z")));
  CHECK_THROWS_WITH(parse_file_axis_mapping("x x z"), Catch::Contains("used twice"));
  CHECK_THROWS_WITH(parse_file_axis_mapping("x y"), Catch::Contains("expected three axes"));
  CHECK_THROWS_WITH(parse_file_axis_mapping("x y z x"), Catch::Contains("expected three axes"));
}

TEST_CASE("a file axis mapping may name the world direction of each file axis", "[axes]") {
  // Same file as above, said the other way: x north, y east, z down.
  CHECK(parse_file_axis_mapping("north,east,down") == parse_file_axis_mapping("y x -z"));
  CHECK(parse_file_axis_mapping("North East Down") == parse_file_axis_mapping("y x -z"));
  // Relative to the model's own frame: a north-east-down model reads a
  // north-east-down file unchanged.
  const Axes ned = axes(D::North, D::East, D::Down);
  CHECK(is_identity(parse_file_axis_mapping("north,east,down", ned)));
  CHECK_THROWS_WITH(parse_file_axis_mapping("north,south,up"), Catch::Contains("each of east-west"));
  CHECK_THROWS_WITH(parse_file_axis_mapping("north,east"), Catch::Contains("expected three axes"));
  CHECK_THROWS_WITH(parse_file_axis_mapping("a b c"),
                    Catch::Contains("axis mapping 'a b c': 'a' is neither x, y, z nor one of"));
}

TEST_CASE("file axis mappings agree with the frames they come from", "[axes]") {
  const D all[6] = {D::East, D::North, D::Up, D::West, D::South, D::Down};
  const Vec3 p{1.5, -2.25, 7.0};
  int frames = 0;
  for (D x : all)
    for (D y : all)
      for (D z : all) {
        const Axes file = axes(x, y, z);
        if (!is_valid(file)) continue;
        for (const Axes& model : {Axes{}, axes(D::North, D::East, D::Down), axes(D::West, D::Up, D::South)}) {
          ++frames;
          const FileAxisMapping m = file_axis_mapping(file, model);
          CHECK(to_model(m, p) == file_to_model(file, model, p));
          CHECK(to_file(m, p) == model_to_file(file, model, p));
          CHECK(mirrors(m) == mapping_mirrors(file, model));
          const std::string names = std::string(direction_name(x)) + "," + direction_name(y) + "," + direction_name(z);
          CHECK(parse_file_axis_mapping(names, model) == m);
        }
      }
  CHECK(frames == 48 * 3);
}

TEST_CASE("every signed permutation round-trips through its text and mirrors by its determinant", "[axes]") {
  const Vec3 p{3, -5, 11};
  for (const FileAxisMapping& m : all_mappings()) {
    INFO(mapping_text(m));
    CHECK(parse_file_axis_mapping(mapping_text(m)) == m);
    CHECK(to_file(m, to_model(m, p)) == p);
    // Determinant of the matrix whose columns are the images of the unit vectors.
    const Vec3 ex = to_model(m, {1, 0, 0}), ey = to_model(m, {0, 1, 0}), ez = to_model(m, {0, 0, 1});
    CHECK(mirrors(m) == (dot(cross(ex, ey), ez) < 0));
  }
  CHECK(all_mappings().size() == 48);
}
