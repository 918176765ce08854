#include "meshcheck/tetgen_opinion.h"

#include <charconv>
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

}  // namespace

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
