#include "surface_writers.h"
#include "core/surface_writers/file_axes.h"
#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace adit::core {

namespace {

// Shortest decimal that reads back to the same double.
void put_number(std::ostream& out, double value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

void put_point(std::ostream& out, Vec3 p) {
  put_number(out, p.x);
  out << ' ';
  put_number(out, p.y);
  out << ' ';
  put_number(out, p.z);
}

void check_indices(const TriangleSurface& s) {
  for (const Triangle& t : s.triangles)
    for (std::uint32_t i : t)
      if (i >= s.vertices.size())
        throw Error("surface '" + s.name + "': triangle index " + std::to_string(i) +
                    " out of range (" + std::to_string(s.vertices.size()) + " vertices)");
}

// Names are written on one line; line breaks would start a new record.
std::string one_line(const std::string& name, const char* fallback) {
  std::string s = name.empty() ? fallback : name;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

Vec3 unit_normal(const TriangleSurface& s, const Triangle& t) {
  Vec3 n = cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]]);
  double length = norm(n);
  return length > 0 ? (1.0 / length) * n : Vec3{0, 0, 0};
}

}  // namespace

void write_obj(std::ostream& out, const std::vector<TriangleSurface>& surfaces) {
  out << "# written by Adit\n";
  std::size_t offset = 1;  // OBJ indices are 1-based and global to the file
  for (const TriangleSurface& s : surfaces) {
    check_indices(s);
    out << "o " << one_line(s.name, "surface") << "\n";
    for (const Vec3& v : s.vertices) {
      out << "v ";
      put_point(out, v);
      out << '\n';
    }
    for (const Triangle& t : s.triangles)
      out << "f " << t[0] + offset << ' ' << t[1] + offset << ' ' << t[2] + offset << '\n';
    offset += s.vertices.size();
  }
}

void write_stl_ascii(std::ostream& out, const std::vector<TriangleSurface>& surfaces) {
  for (const TriangleSurface& s : surfaces) {
    check_indices(s);
    std::string name = one_line(s.name, "surface");
    out << "solid " << name << '\n';
    for (const Triangle& t : s.triangles) {
      out << "  facet normal ";
      put_point(out, unit_normal(s, t));
      out << "\n    outer loop\n";
      for (std::uint32_t i : t) {
        out << "      vertex ";
        put_point(out, s.vertices[i]);
        out << '\n';
      }
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << '\n';
  }
}

void write_stl_binary(std::ostream& out, const std::vector<TriangleSurface>& surfaces) {
  std::uint64_t count = 0;
  for (const TriangleSurface& s : surfaces) {
    check_indices(s);
    count += s.triangles.size();
  }
  if (count > 0xFFFFFFFFull) throw Error("too many triangles for binary STL");
  char header[80] = {};
  std::strncpy(header, "binary STL written by Adit", sizeof header - 1);
  out.write(header, sizeof header);
  auto put_u32 = [&](std::uint32_t v) {
    const char b[4] = {char(v & 0xFF), char((v >> 8) & 0xFF), char((v >> 16) & 0xFF), char(v >> 24)};
    out.write(b, 4);
  };
  auto put_f32 = [&](double value) {
    float f = static_cast<float>(value);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_u32(bits);
  };
  put_u32(static_cast<std::uint32_t>(count));
  for (const TriangleSurface& s : surfaces)
    for (const Triangle& t : s.triangles) {
      Vec3 n = unit_normal(s, t);
      for (double c : {n.x, n.y, n.z}) put_f32(c);
      for (std::uint32_t i : t)
        for (double c : {s.vertices[i].x, s.vertices[i].y, s.vertices[i].z}) put_f32(c);
      out.write("\0\0", 2);  // attribute byte count
    }
}

void write_off(std::ostream& out, const std::vector<TriangleSurface>& surfaces) {
  std::size_t nv = 0, nf = 0;
  for (const TriangleSurface& s : surfaces) {
    check_indices(s);
    nv += s.vertices.size();
    nf += s.triangles.size();
  }
  out << "OFF\n" << nv << ' ' << nf << " 0\n";
  for (const TriangleSurface& s : surfaces)
    for (const Vec3& v : s.vertices) {
      put_point(out, v);
      out << '\n';
    }
  std::size_t offset = 0;
  for (const TriangleSurface& s : surfaces) {
    for (const Triangle& t : s.triangles)
      out << "3 " << t[0] + offset << ' ' << t[1] + offset << ' ' << t[2] + offset << '\n';
    offset += s.vertices.size();
  }
}

void write_surface_file(const std::string& path, const std::vector<TriangleSurface>& surfaces) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".stl" && ext != ".off")
    throw Error(path + ": cannot write surfaces as '" + ext + "' (use .obj, .stl or .off)");
  // Built in memory and renamed into place: an interrupted write never
  // leaves a truncated or empty file.
  std::ostringstream out;
  try {
    if (ext == ".obj") write_obj(out, surfaces);
    else if (ext == ".stl") write_stl_ascii(out, surfaces);
    else write_off(out, surfaces);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  atomic_write(path, out.str());
}

void write_surface_file(const std::string& path, const std::vector<TriangleSurface>& surfaces,
                        const FileAxisMapping& file_axes) {
  write_surface_file(path, in_file_axes(surfaces, file_axes));
}

}  // namespace adit::core
