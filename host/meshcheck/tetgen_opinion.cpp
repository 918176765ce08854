#include "meshcheck/tetgen_opinion.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sys/wait.h>
#include <unistd.h>

namespace adit::core {

namespace {

namespace fs = std::filesystem;

void put_number(std::ostream& out, double value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

// All surfaces in one OFF file: TetGen checks every pair of facets in it.
void write_merged_off(const fs::path& path, const std::vector<TriangleSurface>& surfaces) {
  std::ofstream out(path);
  std::size_t nv = 0, nf = 0;
  for (const auto& s : surfaces) nv += s.vertices.size(), nf += s.triangles.size();
  out << "OFF\n" << nv << ' ' << nf << " 0\n";
  for (const auto& s : surfaces)
    for (const Vec3& v : s.vertices) {
      put_number(out, v.x), out << ' ', put_number(out, v.y), out << ' ', put_number(out, v.z);
      out << '\n';
    }
  std::size_t offset = 0;
  for (const auto& s : surfaces) {
    for (const Triangle& t : s.triangles)
      out << "3 " << t[0] + offset << ' ' << t[1] + offset << ' ' << t[2] + offset << '\n';
    offset += s.vertices.size();
  }
}

// Runs program with args, its stdout and stderr into `log`; returns the
// wait status, or -1 when it could not start.
int run_child(const std::string& program, const std::vector<std::string>& args,
              const fs::path& log, const fs::path& directory) {
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (!out || dup2(fileno(stdout), fileno(stderr)) < 0 || chdir(directory.c_str()) != 0) _exit(127);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

bool before(const MeshTriangleRef& x, const MeshTriangleRef& y) {
  return x.surface != y.surface ? x.surface < y.surface : x.triangle < y.triangle;
}
bool same(const MeshTriangleRef& x, const MeshTriangleRef& y) {
  return x.surface == y.surface && x.triangle == y.triangle;
}

// TetGen writes the intersecting facets to surfaces.1.face with the input's
// 0-based node numbers; each is matched to an input triangle by its nodes.
std::vector<MeshTriangleRef> read_listed_faces(const fs::path& face_file,
                                               const std::vector<TriangleSurface>& surfaces) {
  std::map<std::array<std::size_t, 3>, MeshTriangleRef> by_nodes;
  std::size_t offset = 0;
  for (std::uint32_t si = 0; si < surfaces.size(); ++si) {
    const auto& s = surfaces[si];
    for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
      std::array<std::size_t, 3> key{s.triangles[ti][0] + offset, s.triangles[ti][1] + offset,
                                     s.triangles[ti][2] + offset};
      std::sort(key.begin(), key.end());
      by_nodes.emplace(key, MeshTriangleRef{si, ti});
    }
    offset += s.vertices.size();
  }
  std::vector<MeshTriangleRef> out;
  std::ifstream in(face_file);
  long long count = 0, markers = 0;
  if (!(in >> count >> markers)) return out;
  for (long long i = 0; i < count; ++i) {
    long long id;
    std::array<std::size_t, 3> key;
    if (!(in >> id >> key[0] >> key[1] >> key[2])) break;
    for (long long m = 0; m < markers; ++m) in >> id;
    std::sort(key.begin(), key.end());
    auto it = by_nodes.find(key);
    if (it != by_nodes.end()) out.push_back(it->second);
  }
  std::sort(out.begin(), out.end(), before);
  out.erase(std::unique(out.begin(), out.end(), same), out.end());
  return out;
}

}  // namespace

std::vector<MeshTriangleRef> triangles_in_pairs(const MeshCheckReport& report) {
  std::vector<MeshTriangleRef> out;
  for (const IntersectingPair& p : report.intersecting_pairs) {
    out.push_back(p.first);
    out.push_back(p.second);
  }
  std::sort(out.begin(), out.end(), before);
  out.erase(std::unique(out.begin(), out.end(), same), out.end());
  return out;
}

std::string default_tetgen_program() {
#ifdef ADIT_TETGEN_EXECUTABLE
  if (fs::exists(ADIT_TETGEN_EXECUTABLE)) return ADIT_TETGEN_EXECUTABLE;
#endif
  return "tetgen";
}

TetgenOpinion tetgen_intersection_opinion(const std::vector<TriangleSurface>& surfaces,
                                          const std::string& program) {
  TetgenOpinion opinion;
  std::string pattern = (fs::temp_directory_path() / "adit-tetgen-XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    opinion.message = "cannot create a temporary directory";
    return opinion;
  }
  const fs::path dir(pattern);
  write_merged_off(dir / "surfaces.off", surfaces);
  const int status = run_child(program, {"-d", "surfaces.off"}, dir / "tetgen.log", dir);
  std::ifstream in(dir / "tetgen.log");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  opinion.intersecting_triangles = read_listed_faces(dir / "surfaces.1.face", surfaces);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) == 127) {
    opinion.message = program + " did not run to completion";
    return opinion;
  }
  std::smatch match;
  if (std::regex_search(log, match, std::regex("Found (\\d+) pairs of faces are intersecting"))) {
    opinion.ran = true;
    opinion.intersecting_pairs = std::stoll(match[1].str());
    opinion.message = match[0].str();
  } else if (log.find("No faces are intersecting") != std::string::npos) {
    opinion.ran = true;
    opinion.message = "No faces are intersecting";
  } else {
    opinion.message = program + " gave no intersection summary";
  }
  return opinion;
}

}  // namespace adit::core
