// The handshake reader on good, foreign, truncated and corrupted files: it
// decides from the bytes alone and never crashes. The versioning rule and
// the layout signature's coverage of the boundary types.
#include "test_folders.h"

#include "core/plugins/handshake.h"

#include <adit/plugin_info.h>
#include <adit/version.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <random>

using adit::core::read_handshake;
using namespace adit::test;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("the good fixture's record is read and accepted") {
  adit::core::Handshake h = read_handshake(fixture("good_plugin.so"));
  CHECK(h.compatible);
  CHECK(h.reason.empty());
  CHECK(h.id == "test.good");
  CHECK(h.kinds == "importer");
}

TEST_CASE("files that are not ELF shared libraries are refused with a reason") {
  TemporaryFolder folder;
  write_text(folder.file("text.so"), std::string(100, '#') + " a text file, longer than an ELF header\n");
  write_text(folder.file("empty.so"), "");
  CHECK(read_handshake(folder.file("text.so")).reason == "not an ELF shared library");
  CHECK(read_handshake(folder.file("empty.so")).reason == "not an ELF shared library (file too short)");
  CHECK(read_handshake(folder.file("absent.so")).reason == "cannot open the file");
}

TEST_CASE("every truncation of a plugin is refused, never accepted and never a crash") {
  const std::string bytes = read_bytes(fixture("good_plugin.so"));
  REQUIRE(bytes.size() > 1000);
  TemporaryFolder folder;
  const std::string path = folder.file("cut.so");
  // Section headers sit at the end of the file, so any cut loses them.
  for (std::size_t size : {std::size_t(0), std::size_t(16), std::size_t(63), std::size_t(64), std::size_t(200),
                           bytes.size() / 2, bytes.size() - 64, bytes.size() - 1}) {
    write_text(path, bytes.substr(0, size));
    adit::core::Handshake h = read_handshake(path);
    INFO("cut to " << size << " bytes: " << h.reason);
    CHECK_FALSE(h.compatible);
    CHECK_FALSE(h.reason.empty());
  }
}

TEST_CASE("randomly corrupted plugins give a verdict without crashing") {
  const std::string bytes = read_bytes(fixture("good_plugin.so"));
  TemporaryFolder folder;
  const std::string path = folder.file("corrupt.so");
  std::mt19937 generator(42);  // fixed seed: the same corruptions every run
  std::uniform_int_distribution<std::size_t> header_byte(0, 63);
  std::uniform_int_distribution<std::size_t> tail_byte(bytes.size() > 4096 ? bytes.size() - 4096 : 0, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  for (int round = 0; round < 300; ++round) {
    std::string damaged = bytes;
    for (int k = 0; k < 4; ++k) {
      // The ELF header and the section headers at the end are what is parsed.
      std::size_t at = (k % 2 == 0) ? header_byte(generator) : tail_byte(generator);
      damaged[at] = static_cast<char>(value(generator));
    }
    write_text(path, damaged);
    adit::core::Handshake h = read_handshake(path);
    CHECK((h.compatible || !h.reason.empty()));
  }
}

namespace {

// A record as a plugin of SDK major.minor would write it, whose layout
// lists the first `slots` boundary types with the host's sizes.
adit::PluginInfo record(std::uint32_t major, std::uint32_t minor, std::uint32_t slots) {
  adit::PluginInfo info{};
  info.sdk_major = major;
  info.sdk_minor = minor;
  info.layout = adit::current_layout();
  info.layout.count = slots;
  for (std::uint32_t s = slots; s < static_cast<std::uint32_t>(adit::kLayoutCapacity); ++s) info.layout.slot[s] = 0;
  return info;
}

}  // namespace

TEST_CASE("versioning: same major, not a newer minor, and the layout of every type the plugin knows") {
  using adit::core::handshake_problem;
  const adit::LayoutSignature host = adit::current_layout();
  const std::uint32_t all = host.count;
  // The host's own version and layout.
  CHECK(handshake_problem(record(2, 3, all), 2, 3, host).empty());
  // An older minor knows a prefix of the boundary types (slots are only
  // appended within a major); those it knows must match.
  CHECK(handshake_problem(record(2, 1, all - 4), 2, 3, host).empty());
  adit::PluginInfo older = record(2, 1, all - 4);
  older.layout.slot[2] += 8;
  CHECK(handshake_problem(older, 2, 3, host) ==
        "data layout differs (slot 2: plugin " + std::to_string(host.slot[2] + 8) + ", host " +
            std::to_string(host.slot[2]) + "; sizeof Vec3): built with another compiler, standard library or SDK");
  // The host's minor lists exactly the host's types.
  CHECK(handshake_problem(record(2, 3, all - 1), 2, 3, host) ==
        "data layout differs (the plugin's record lists " + std::to_string(all - 1) +
            " boundary types, SDK 2.3 has " + std::to_string(all) + "): built with another SDK");
  CHECK_FALSE(handshake_problem(record(2, 1, all + 1), 2, 3, host).empty());
  CHECK_FALSE(handshake_problem(record(2, 1, adit::kLayoutCapacity + 1), 2, 3, host).empty());
  // Newer minor and other majors, either way.
  CHECK(handshake_problem(record(2, 4, all), 2, 3, host) == "built for SDK 2.4, newer than the host's 2.3");
  CHECK(handshake_problem(record(1, 9, all), 2, 3, host) == "built for SDK 1.9, host has 2.3");
  CHECK(handshake_problem(record(3, 0, all), 2, 3, host) == "built for SDK 3.0, host has 2.3");
}

TEST_CASE("the layout signature covers every type that crosses the plugin boundary") {
  const adit::LayoutSignature layout = adit::current_layout();
  REQUIRE(layout.count == static_cast<std::uint32_t>(adit::kLayoutSlots));
  const auto slot_of = [](const std::string& name) {
    for (int s = 0; s < adit::kLayoutSlots; ++s)
      if (name == adit::kLayoutSlotNames[s]) return s;
    FAIL("no layout slot for " << name);
    return -1;
  };
  // What the interfaces take and return (sdk/include/adit/*.h).
  CHECK(layout.slot[slot_of("SolveStats")] == sizeof(adit::SolveStats));
  CHECK(layout.slot[slot_of("PointResult")] == sizeof(adit::PointResult));
  CHECK(layout.slot[slot_of("ImportedData")] == sizeof(adit::ImportedData));
  CHECK(layout.slot[slot_of("VisualInput")] == sizeof(adit::VisualInput));
  CHECK(layout.slot[slot_of("ParamValues")] == sizeof(adit::ParamValues));
  CHECK(layout.slot[slot_of("SolveProblem")] == sizeof(adit::SolveProblem));
  CHECK(layout.slot[slot_of("RenderGeometry")] == sizeof(adit::RenderGeometry));
  CHECK(layout.slot[slot_of("PointSet")] == sizeof(adit::PointSet));
  CHECK(layout.slot[slot_of("FieldStress")] == sizeof(adit::FieldStress));
  // The order of the first slots never changes within a major.
  CHECK(layout.slot[3] == sizeof(adit::Polyline));
  // SDK 2.2 appended the dataset importer's types after the 25 of 2.1.
  CHECK(slot_of("LabelledPoints") == 25);
  CHECK(layout.slot[slot_of("LabelledPoints")] == sizeof(adit::LabelledPoints));
  CHECK(layout.slot[slot_of("SegmentSet")] == sizeof(adit::SegmentSet));
  CHECK(layout.slot[slot_of("ImportedDataset")] == sizeof(adit::ImportedDataset));
}

TEST_CASE("a plugin built for SDK 2.1 (25 boundary types) loads on this SDK") {
  using adit::core::handshake_problem;
  REQUIRE(ADIT_SDK_VERSION_MAJOR == 2);
  REQUIRE(ADIT_SDK_VERSION_MINOR >= 2);
  const adit::LayoutSignature host = adit::current_layout();
  CHECK(handshake_problem(record(2, 1, 25), ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR, host).empty());
  CHECK(handshake_problem(record(2, 0, 25), ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR, host).empty());
  // Claiming 2.1 with the 2.2 types is a record no 2.1 SDK writes, but its
  // prefix matches, so it is accepted too; more slots than the host has are not.
  CHECK_FALSE(handshake_problem(record(2, 1, host.count + 1), ADIT_SDK_VERSION_MAJOR, ADIT_SDK_VERSION_MINOR, host)
                  .empty());
}

TEST_CASE("the CMake package version is the SDK version of version.h") {
  // Written by write_basic_package_version_file from project(VERSION), which
  // the top-level CMakeLists.txt reads from version.h.
  const std::string config = read_bytes(std::string(ADIT_BINARY_DIR) + "/sdk/AditConfigVersion.cmake");
  REQUIRE_FALSE(config.empty());
  const std::string expected = "set(PACKAGE_VERSION \"" ADIT_STRINGIFY(ADIT_SDK_VERSION_MAJOR) "." ADIT_STRINGIFY(
      ADIT_SDK_VERSION_MINOR) "." ADIT_STRINGIFY(ADIT_SDK_VERSION_PATCH) "\")";
  CHECK(config.find(expected) != std::string::npos);
}
