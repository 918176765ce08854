// `adit probe MODEL --points P.csv -o OUT.csv [--set key=value]...`: stresses
// and displacements at listed points (x,y,z columns, model coordinates), and
// the strength factor when the material has a failure criterion. With
// `--line X0,Y0,Z0,X1,Y1,Z1 --samples N` the points are evenly spaced along a
// line (the borehole or pillar-centre plot), with their distance from the start.
#include "arguments.h"
#include "command.h"
#include "model_solve.h"

#include "core/analysis/line_query.h"
#include "core/model/atomic_write.h"
#include "core/model/model.h"

#include <adit/error.h>
#include <adit/solver.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

namespace adit::cli {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  std::istringstream in(s);
  in >> v;
  return in && in.peek() == std::char_traits<char>::eof() && std::isfinite(v);
}

// x, y, z columns by header name (any order, other columns ignored), or the
// first three columns when the first line is numeric.
std::vector<Vec3> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read points file '" + path + "'");
  std::vector<Vec3> points;
  std::string line;
  int column[3] = {0, 1, 2};
  std::size_t line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv(line);
    double probe;
    if (first && !cells.empty() && !parse_number(cells[0], probe)) {
      first = false;
      int found = 0;
      for (int k = 0; k < 3; ++k)
        for (std::size_t c = 0; c < cells.size(); ++c) {
          std::string name = cells[c];
          for (char& ch : name)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          if (name == std::string(1, "xyz"[k])) column[k] = static_cast<int>(c), ++found;
        }
      if (found != 3)
        throw Error(path + ":" + std::to_string(line_no) + ": header needs x, y and z columns");
      continue;
    }
    first = false;
    double v[3];
    for (int k = 0; k < 3; ++k)
      if (column[k] >= static_cast<int>(cells.size()) || !parse_number(cells[column[k]], v[k]))
        throw Error(path + ":" + std::to_string(line_no) + ": '" + "xyz"[k] + "' is not a number");
    points.push_back({v[0], v[1], v[2]});
  }
  if (points.empty()) throw Error(path + ": no points");
  return points;
}

// --line X0,Y0,Z0,X1,Y1,Z1 with --samples N: N points from start to end.
std::vector<Vec3> line_points(const std::string& line, const std::string& samples_text) {
  std::vector<std::string> cells = split_csv(line);
  double v[6];
  if (cells.size() != 6)
    throw UsageError("--line needs six numbers X0,Y0,Z0,X1,Y1,Z1, got '" + line + "'");
  for (int k = 0; k < 6; ++k)
    if (!parse_number(cells[k], v[k]))
      throw UsageError("--line: '" + cells[k] + "' is not a finite number");
  double samples = 0;
  if (!parse_number(samples_text, samples) || samples != std::floor(samples) || samples < 2 ||
      samples > 1e6)
    throw UsageError("--samples must be a whole number from 2 to 1000000, got '" + samples_text +
                     "'");
  const Vec3 a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]};
  if (distance(a, b) == 0) throw UsageError("--line: the start and end points are the same");
  return core::line_points(a, b, static_cast<int>(samples));
}

int run_probe(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--force", "--no-cache", "--resolve"},
                      {"--points", "--line", "--samples", "--out", "-o", "--plugin", "--threads"},
                      {"--set"});
  SolveRequest request;
  request.model_path = arguments.required_positional(0, "MODEL");
  if (arguments.positional().size() > 1)
    throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  const std::optional<std::string> points_path = arguments.option("--points"),
                                   line = arguments.option("--line");
  if (!points_path && !line) throw UsageError("missing --points P.csv or --line X0,Y0,Z0,X1,Y1,Z1");
  if (points_path && line) throw UsageError("give --points or --line, not both");
  if (!line && arguments.option("--samples")) throw UsageError("--samples goes with --line");
  std::optional<std::string> out_path = arguments.option("-o");
  if (!out_path) out_path = arguments.option("--out");
  if (!out_path) throw UsageError("missing -o OUT.csv");
  request.overrides = arguments.repeated("--set");
  request.plugin = arguments.option("--plugin");
  request.threads = arguments.option("--threads");
  request.force = arguments.flag("--force");
  request.evaluate_grids = false;
  request.reuse_kept = !arguments.flag("--no-cache") && !arguments.flag("--resolve");
  request.work = "probing";
  const std::vector<Vec3> points =
      line ? line_points(*line, arguments.option("--samples").value_or("101"))
           : read_points(*points_path);
  const std::string source = line ? "--line" : *points_path;  // what a strength factor error names

  return exit_code_of("probe", [&] {
    with_solved_model(request, [&](const SolvedModel& solved, Progress& progress) {
      core::PointQuery query =
          core::query_points(solved.solution, points, solved.strength, source, progress);
      query.along_line = line.has_value();
      core::atomic_write(*out_path, core::query_csv(query));
      std::cout << "probed " << points.size() << " points; wrote " << *out_path << "\n";
    });
    return kExitOk;
  });
}

CommandRegistration registration(
    {"probe", "stresses and displacements at points listed in a CSV file",
     "usage: adit probe MODEL --points P.csv -o OUT.csv [--set key=value]... [--plugin ID] "
     "[--threads N]\n"
     "                  [--force] [--no-cache]\n"
     "       adit probe MODEL --line X0,Y0,Z0,X1,Y1,Z1 [--samples N] -o OUT.csv [...]\n\n"
     "The model's meshes are checked first; defects are refused (exit code 1).\n"
     "P.csv has x,y,z columns (model coordinates; a header line names them, other\n"
     "columns are ignored). OUT.csv has x,y,z,sxx,syy,szz,sxy,syz,szx,s1,s2,s3,\n"
     "ux,uy,uz,inside: stresses in MPa, compression positive, s1 >= s2 >= s3;\n"
     "displacements in m; inside = 1 (and no values) for points in an opening.\n"
     "When the material assigns a failure criterion, a last column strength_factor\n"
     "holds the strength factor by the model's method (see `adit solve --help`).\n"
     "With --line, N points (default 101) evenly spaced from (X0,Y0,Z0) to\n"
     "(X1,Y1,Z1), both ends included, and a first column distance (m from the\n"
     "start): a borehole or pillar-centre plot. OUT.csv is written atomically.\n\n"
     "  --set key=value   override a model value (repeatable)\n"
     "  --plugin ID       the solver component\n"
     "  --threads N       worker threads\n"
     "  --force           solve even when the mesh check finds defects (wrong results)\n"
     "  --no-cache        solve again even when the model's kept results are current\n"
     "                    (alias --resolve)\n\n"
     "The model's kept results (MODEL.results/, see adit solve) are used when current\n"
     "(\"adit: using results from ...\" on stderr); stale ones are solved again.\n",
     run_probe});

}  // namespace
}  // namespace adit::cli
