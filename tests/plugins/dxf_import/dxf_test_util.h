// Helpers for the DXF importer tests: the copied drawings, an independent
// plain-text reader of DXF group pairs (to count entities and read values
// without dxflib), and a builder for small synthetic drawings.
#pragma once

#include "dxf_reader.h"

#include <adit/viz/file_bytes.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace adit::dxf::test {

inline std::string data_path(const std::string& name) {
  return std::string(ADIT_SOURCE_DIR) + "/tests/plugins/dxf_import/data/" + name;
}

inline ImportedData read(const std::string& name, DxfReadOptions options = {}) {
  SilentProgress progress;
  const std::string path = data_path(name);
  return read_dxf(path, viz::read_file_bytes(path), options, progress);
}

inline ImportedData read_text(const std::string& text, DxfReadOptions options = {}) {
  SilentProgress progress;
  return read_dxf("t.dxf", text, options, progress);
}

// One "0" record and the pairs after it.
struct Record {
  std::string type;
  std::vector<std::pair<int, std::string>> pairs;
  double real(int code, double fallback = 0) const {
    for (const auto& [c, v] : pairs)
      if (c == code) return std::stod(v);
    return fallback;
  }
  std::string text(int code) const {
    for (const auto& [c, v] : pairs)
      if (c == code) return v;
    return "";
  }
  std::vector<double> reals(int code) const {
    std::vector<double> out;
    for (const auto& [c, v] : pairs)
      if (c == code) out.push_back(std::stod(v));
    return out;
  }
};

inline std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  return s.substr(i);
}

inline std::vector<Record> records(const std::string& name) {
  std::ifstream in(data_path(name));
  std::vector<Record> out;
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) {
    const int c = std::stoi(trimmed(code));
    if (c == 0) out.push_back({trimmed(value), {}});
    else if (!out.empty()) out.back().pairs.emplace_back(c, trimmed(value));
  }
  return out;
}

inline std::size_t count(const std::vector<Record>& rs, const std::string& type) {
  std::size_t n = 0;
  for (const Record& r : rs) n += r.type == type;
  return n;
}

// The polyline the importer named `name` ("ELLIPSE 1F"), or nullptr.
inline const Polyline* named(const ImportedData& data, const std::string& name) {
  for (const Polyline& p : data.polylines)
    if (p.name == name) return &p;
  return nullptr;
}

// Builds DXF text from pairs.
class DxfText {
 public:
  DxfText& pair(int code, const std::string& value) {
    text_ << code << "\n" << value << "\n";
    return *this;
  }
  DxfText& pair(int code, double value) {
    std::ostringstream v;
    v.precision(17);
    v << value;
    return pair(code, v.str());
  }
  DxfText& point(int base, double x, double y, double z) {
    return pair(base, x).pair(base + 10, y).pair(base + 20, z);
  }
  std::string str() const { return text_.str(); }

 private:
  std::ostringstream text_;
};

}  // namespace adit::dxf::test
