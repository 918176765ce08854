#include "core/conformance/importer_samples.h"

#include <cstdint>
#include <cstring>

namespace adit::core::conformance {

namespace {

// The unit tetrahedron, faces counter-clockwise seen from outside.
const double kVertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string obj() {
  std::string text = "# tetrahedron\no tetrahedron\n";
  for (const auto& v : kVertices)
    text += "v " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& f : kFaces)
    text += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return text;
}

std::string off() {
  std::string text = "OFF\n4 4 0\n";
  for (const auto& v : kVertices)
    text += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& f : kFaces)
    text += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return text;
}

void normal_of(const int* f, float out[3]) {
  const double* a = kVertices[f[0]];
  const double* b = kVertices[f[1]];
  const double* c = kVertices[f[2]];
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  out[0] = static_cast<float>(u[1] * w[2] - u[2] * w[1]);
  out[1] = static_cast<float>(u[2] * w[0] - u[0] * w[2]);
  out[2] = static_cast<float>(u[0] * w[1] - u[1] * w[0]);
}

std::string ascii_stl() {
  std::string text = "solid tetrahedron\n";
  for (const auto& f : kFaces) {
    float n[3];
    normal_of(f, n);
    text += "  facet normal " + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]) +
            "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const double* v = kVertices[f[k]];
      text += "      vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid tetrahedron\n";
}

// Binary STL: 80-byte header, uint32 count, then per facet 12 little-endian
// floats and a uint16 attribute count. The header must not start with
// "solid", or readers take it for ASCII.
std::string binary_stl() {
  std::string bytes(80, '\0');
  std::memcpy(&bytes[0], "binary STL tetrahedron", 22);
  auto put = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const std::uint32_t count = 4;
  put(&count, sizeof count);
  for (const auto& f : kFaces) {
    float n[3];
    normal_of(f, n);
    put(n, sizeof n);
    for (int k = 0; k < 3; ++k) {
      float v[3] = {static_cast<float>(kVertices[f[k]][0]), static_cast<float>(kVertices[f[k]][1]),
                    static_cast<float>(kVertices[f[k]][2])};
      put(v, sizeof v);
    }
    const std::uint16_t attributes = 0;
    put(&attributes, sizeof attributes);
  }
  return bytes;
}

// An R12 drawing: one closed POLYLINE (a 10 m square on layer TUNNEL) and one
// LINE on layer 0. Group codes and values alternate, one per line.
std::string dxf() {
  std::string text = "0\nSECTION\n2\nENTITIES\n";
  text += "0\nPOLYLINE\n8\nTUNNEL\n66\n1\n70\n1\n10\n0.0\n20\n0.0\n30\n0.0\n";
  const double square[4][2] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (const auto& p : square)
    text += "0\nVERTEX\n8\nTUNNEL\n10\n" + std::to_string(p[0]) + "\n20\n" + std::to_string(p[1]) + "\n30\n5.0\n";
  text += "0\nSEQEND\n8\nTUNNEL\n";
  text += "0\nLINE\n8\n0\n10\n0.0\n20\n0.0\n30\n0.0\n11\n10.0\n21\n10.0\n31\n0.0\n";
  text += "0\nENDSEC\n0\nEOF\n";
  return text;
}

// A seismic event catalogue: split origin time, depth positive down, a NaN
// cell, as the ToC2ME catalogue is laid out.
std::string event_catalogue(char delimiter) {
  const std::string rows[] = {"EventID,Year,Month,Day,Hour,Minute,Second,Easting (m),Northing (m),Depth (m),Magnitude",
                              "1,2016,10,26,3,15,35.882,484535.5,6023072.25,3613,-0.21",
                              "2,2016,10,26,21,39,57.252,484685,6023172,3917,NaN",
                              "3,2016,10,27,1,24,1.054,484535,6023122,3822,0.14"};
  std::string text;
  for (std::string row : rows) {
    for (char& c : row)
      if (c == ',') c = delimiter;
    text += row + "\n";
  }
  return text;
}

std::string with_delimiter(std::string text, char delimiter) {
  for (char& c : text)
    if (c == ',') c = delimiter;
  return text;
}

const char* const kSensors = "name,easting (m),northing (m),depth (m),gain\nG01,484535.5,6023072.25,3613,1\n"
                             "G02,484685,6023172,3917,NaN\nG03,484535,6023122,3822,2\n";
const char* const kRays = "source_x,source_y,source_z,receiver_x,receiver_y,receiver_z,travel_time\n"
                          "10,20,-300,0,0,-250,0.0125\n11,21,-301,5,0,-250,0.02\n";

// A 2 x 2 x 2 lattice of velocity and confidence, rows in reverse order.
std::string grid_points() {
  std::string text = "x,y,z,velocity,confidence\n";
  for (int n = 7; n >= 0; --n)
    text += std::to_string(100 + 10 * (n & 1)) + "," + std::to_string(-50 + 10 * ((n >> 1) & 1)) + "," +
            std::to_string(-400 + 10 * (n >> 2)) + "," + std::to_string(5000 + 50 * n) + "," +
            std::to_string(0.125 * n) + "\n";
  return text;
}

}  // namespace

std::vector<SampleFile> builtin_dataset_samples(const std::string& extension) {
  const char delimiter = extension == ".tsv" ? '\t' : extension == ".csv" ? ',' : '\0';
  if (!delimiter) return {};
  return {{"sensors", with_delimiter(kSensors, delimiter)},
          {"ray paths", with_delimiter(kRays, delimiter)},
          {"grid points", with_delimiter(grid_points(), delimiter)}};
}

std::vector<SampleFile> builtin_samples(const std::string& extension) {
  if (extension == ".obj") return {{"OBJ tetrahedron", obj()}};
  if (extension == ".off") return {{"OFF tetrahedron", off()}};
  if (extension == ".stl") return {{"ASCII STL tetrahedron", ascii_stl()}, {"binary STL tetrahedron", binary_stl()}};
  if (extension == ".dxf") return {{"DXF closed polyline and line", dxf()}};
  if (extension == ".csv") return {{"CSV event catalogue", event_catalogue(',')}};
  if (extension == ".tsv") return {{"TSV event catalogue", event_catalogue('\t')}};
  return {};
}

}  // namespace adit::core::conformance
