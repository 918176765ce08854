// Shared by the catalogue importer's tests: write a CSV into a test case's
// own folder and read it with the reader.
#pragma once

#include "catalogue_reader.h"

#include <catch2/catch.hpp>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

namespace adit::catalogue::test {

// A folder of its own per test case (CTest runs cases in parallel).
inline std::filesystem::path case_folder() {
  const std::string name = Catch::getResultCapture().getCurrentTestName();
  std::string safe;
  for (char c : name) safe += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("adit-catalogue-" + safe.substr(0, 80));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_text(const std::string& file_name, const std::string& text) {
  const std::filesystem::path path = case_folder() / file_name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

inline ImportedData read_text(const std::string& file_name, const std::string& text,
                              const CatalogueOptions& options = {}) {
  const std::string path = write_text(file_name, text);
  SilentProgress progress;
  return read_catalogue(path, text, options, progress);
}

// The reference for origin times: glibc's timegm, not the importer's code.
inline double utc_seconds(int year, int month, int day, int hour, int minute, double second) {
  std::tm t{};
  t.tm_year = year - 1900;
  t.tm_mon = month - 1;
  t.tm_mday = day;
  t.tm_hour = hour;
  t.tm_min = minute;
  return static_cast<double>(timegm(&t)) + second;
}

inline const Field& attribute(const ImportedData& data, const std::string& name) {
  REQUIRE(data.point_sets.size() == 1);
  const Field* f = data.point_sets[0].attributes.find(name);
  INFO("attribute " << name);
  REQUIRE(f);
  return *f;
}

inline std::string warning_starting(const ImportedData& data, const std::string& prefix) {
  for (const std::string& w : data.warnings)
    if (w.rfind(prefix, 0) == 0) return w;
  return {};
}

}  // namespace adit::catalogue::test
