// `adit interpolate POINTS.csv --field NAME --grid ORIGIN,SIZE,CELLS -o OUT.vti
// [--plugin ID] [--param name=value]...`: fits scattered samples (overcoring
// stresses, tomography velocities) with an interpolator plugin and writes
// its values on a grid as VTK image data. The CSV has a header naming its
// columns; x, y, z and the field are read, other columns ignored.
#include "arguments.h"
#include "command.h"
#include "grid_argument.h"
#include "terminal_progress.h"

#include "core/io/vtk_writer.h"
#include "core/model/grid_lattice.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"

#include <adit/file_checks.h>
#include <adit/interpolator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace adit::cli {
namespace {

constexpr const char* kDefaultInterpolator = "adit.interpolator.hardy_multiquadric";

// ---------------------------------------------------------------- the CSV

struct Samples {
  std::vector<Vec3> points;
  std::vector<double> values;
};

std::string trimmed(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t\r\"");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\"") - first + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Blank lines and lines starting with '#' are skipped; every other row must
// hold a finite number in each used column, or the file is refused naming
// the line and column.
Samples read_samples(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot be opened");
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_number;
    if (!trimmed(line).empty() && trimmed(line)[0] != '#') header = cells_of(line);
  }
  if (header.empty()) throw Error(path + ": empty file (a header x,y,z," + field + " is expected)");
  auto column = [&](const std::string& name, bool exact_case) -> std::size_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (exact_case ? header[i] == name : lower(header[i]) == lower(name)) return i;
    std::string known;
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw Error(path + ":" + std::to_string(line_number) + ": no column '" + name + "' in the header (columns: " +
                known + ")");
  };
  const std::size_t used[4] = {column("x", false), column("y", false), column("z", false), column(field, true)};
  const char* names[4] = {"x", "y", "z", field.c_str()};

  Samples samples;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trimmed(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = cells_of(line);
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (cells.size() != header.size())
      throw Error(where + std::to_string(cells.size()) + " columns, the header has " + std::to_string(header.size()));
    double v[4];
    for (int c = 0; c < 4; ++c) {
      const std::string& text = cells[used[c]];
      char* end = nullptr;
      v[c] = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') throw Error(where + "column '" + names[c] + "': '" + text + "' is not a number");
      if (!std::isfinite(v[c])) throw Error(where + "column '" + names[c] + "': '" + text + "' is not finite");
    }
    samples.points.push_back({v[0], v[1], v[2]});
    samples.values.push_back(v[3]);
  }
  if (samples.points.empty()) throw Error(path + ": no data rows after the header");
  return samples;
}

// -------------------------------------------------------------- the grid

// ------------------------------------------------------------ the command

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_interpolate(const std::vector<std::string>& args) {
  Arguments arguments(args, {}, {"--field", "--plugin", "--grid", "--out", "-o"}, {"--param"});
  const std::string& input = arguments.required_positional(0, "POINTS.csv");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  const std::optional<std::string> field = arguments.option("--field");
  if (!field || field->empty()) throw UsageError("--field NAME is required (the CSV column to interpolate)");
  const std::optional<std::string> grid_text = arguments.option("--grid");
  if (!grid_text) throw UsageError("--grid ORIGIN,SIZE,CELLS is required");
  std::optional<std::string> out = arguments.option("--out");
  if (!out) out = arguments.option("-o");
  if (!out) throw UsageError("-o OUT.vti is required");
  const core::GridSpec spec = parse_grid_argument(*grid_text, "interpolated", true);
  const std::string id = arguments.option("--plugin").value_or(kDefaultInterpolator);

  if (const std::optional<std::string> problem = not_a_data_file(input)) {
    std::cerr << "adit interpolate: " << input << ": " << *problem << "\n";
    return kExitUsage;
  }
  Samples samples;
  try {
    samples = read_samples(input, *field);
  } catch (const Error& e) {
    std::cerr << "adit interpolate: " << e.what() << "\n";
    return kExitUsage;
  }

  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const core::ComponentEntry* entry = registry.find(id);
  if (!entry || entry->kind != Kind::Interpolator) registry.create<Interpolator>(id);  // throws, listing them
  const ParamValues params = core::values_from_assignments(entry->parameters, arguments.repeated("--param"));
  const std::shared_ptr<Interpolator> interpolator = registry.create<Interpolator>(id);

  Grid3D grid = core::make_grid(spec);
  Field values{*field, FieldKind::Scalar, "", std::vector<double>(grid.point_count())};
  const auto fit_start = std::chrono::steady_clock::now();
  double fit_seconds = 0;
  {
    TerminalProgress progress;  // Ctrl+C: exits 130 with nothing written
    const std::unique_ptr<Interpolant> interpolant =
        core::call_plugin(id, [&] { return interpolator->fit(samples.points, samples.values, params, progress); });
    fit_seconds = seconds_since(fit_start);
    for (int k = 0; k < grid.dims[2]; ++k) {
      progress.check();
      progress.report(static_cast<double>(k) / grid.dims[2], "evaluating the grid");
      for (int j = 0; j < grid.dims[1]; ++j)
        for (int i = 0; i < grid.dims[0]; ++i) values.values[grid.index(i, j, k)] = interpolant->value(grid.point(i, j, k));
    }
    progress.finish();
  }
  const double total_seconds = seconds_since(fit_start);
  grid.fields.fields.push_back(std::move(values));
  core::ResultMetadata metadata;
  metadata.model_name = input;
  metadata.solver_id = id;
  for (const auto& [name, value] : params.all()) metadata.solver_settings.emplace_back(name, core::format_value(value));
  core::write_vti(*out, grid, metadata);
  std::cout << "interpolated '" << *field << "' from " << samples.points.size() << " points with " << id << " ("
            << (interpolator->exact() ? "exact" : "not exact") << ") onto " << grid.dims[0] << " x " << grid.dims[1]
            << " x " << grid.dims[2] << " points: " << *out << "\n"
            << "fit " << fit_seconds << " s, grid " << total_seconds - fit_seconds << " s\n";
  return kExitOk;
}

CommandRegistration registration(
    {"interpolate", "interpolate scattered samples from a CSV onto a grid (.vti) with an interpolator plugin",
     "usage: adit interpolate POINTS.csv --field NAME --grid ORIGIN,SIZE,CELLS -o OUT.vti\n"
     "                        [--plugin ID] [--param name=value]...\n\n"
     "Fits the column NAME of POINTS.csv at its x, y, z (columns named in a header\n"
     "line; others are ignored; '#' lines and blank lines skipped) with an\n"
     "interpolator plugin and writes its values at every point of the grid as VTK\n"
     "image data (ParaView opens it). A row with a missing or non-numeric cell is\n"
     "refused with its line number; coinciding points are refused by the plugin.\n\n"
     "  --field NAME          the column to interpolate (its exact name)\n"
     "  --grid ORIGIN,SIZE,CELLS   ox,oy,oz,sx,sy,sz,nx,ny,nz: the box's corner and\n"
     "                        size in m and its cells per axis (cells + 1 points;\n"
     "                        a flat axis has size 0 and 0 cells)\n"
     "  -o, --out OUT.vti     the grid file to write\n"
     "  --plugin ID           the interpolator (default adit.interpolator.hardy_multiquadric;\n"
     "                        `adit plugins` lists them)\n"
     "  --param name=value    one of its parameters\n\n"
     "Ctrl+C stops with exit code 130 and nothing written. Exit code 0 on success,\n"
     "2 when the input cannot be read or on bad usage.\n",
     run_interpolate});

}  // namespace
}  // namespace adit::cli
