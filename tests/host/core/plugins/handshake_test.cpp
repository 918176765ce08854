// The handshake reader on good, foreign, truncated and corrupted files: it
// decides from the bytes alone and never crashes.
#include "test_folders.h"

#include "core/plugins/handshake.h"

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
