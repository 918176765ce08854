// Shared by the array importer's tests: a folder of its own per test case
// (CTest runs cases in parallel) to write small files into.
#pragma once

#include <catch2/catch.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

namespace adit::array::test {

inline std::filesystem::path case_folder() {
  const std::string name = Catch::getResultCapture().getCurrentTestName();
  std::string safe;
  for (char c : name) safe += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("adit-array-" + safe.substr(0, 80));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_text(const std::string& file_name, const std::string& text) {
  const std::filesystem::path path = case_folder() / file_name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

}  // namespace adit::array::test
