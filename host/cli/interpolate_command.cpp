// `adit interpolate POINTS.csv --field NAME --grid ORIGIN,SIZE,CELLS -o OUT.vti
// [--plugin ID] [--param name=value]...`: fits scattered samples (overcoring
// stresses, tomography velocities) with an interpolator plugin and writes
// its values on a grid as VTK image data. The CSV has a header naming its
// columns; x, y, z and the field are read, other columns ignored.
#include "arguments.h"
#include "command.h"
#include "grid_argument.h"
#include "terminal_progress.h"

#include "core/interpolation/grid_interpolation.h"
#include "core/io/vtk_writer.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_registry.h"

#include <adit/file_checks.h>
#include <adit/interpolator.h>

#include <iostream>

namespace adit::cli {
namespace {

constexpr const char* kDefaultInterpolator = "adit.interpolator.hardy_multiquadric";

int run_interpolate(const std::vector<std::string>& args) {
  Arguments arguments(args, {}, {"--field", "--plugin", "--grid", "--out", "-o"}, {"--param"});
  const std::string& input = arguments.required_positional(0, "POINTS.csv");
  if (arguments.positional().size() > 1)
    throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  const std::optional<std::string> field = arguments.option("--field");
  if (!field || field->empty())
    throw UsageError("--field NAME is required (the CSV column to interpolate)");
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
  core::ScatteredSamples samples;
  try {
    samples = core::read_samples_csv(input, *field);
  } catch (const Error& e) {
    std::cerr << "adit interpolate: " << e.what() << "\n";
    return kExitUsage;
  }

  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const core::ComponentEntry* entry = registry.find(id);
  if (!entry || entry->kind != Kind::Interpolator)
    registry.create<Interpolator>(id);  // throws, listing them
  const ParamValues params =
      core::values_from_assignments(entry->parameters, arguments.repeated("--param"));
  const std::shared_ptr<Interpolator> interpolator = registry.create<Interpolator>(id);

  core::GridInterpolation result;
  {
    TerminalProgress progress;  // Ctrl+C: exits 130 with nothing written
    result =
        core::interpolate_onto_grid(*interpolator, id, samples, params, spec, *field, progress);
    progress.finish();
  }
  const Grid3D& grid = result.grid;
  core::ResultMetadata metadata;
  metadata.model_name = input;
  metadata.solver_id = id;
  for (const auto& [name, value] : params.all())
    metadata.solver_settings.emplace_back(name, core::format_value(value));
  core::write_vti(*out, grid, metadata);
  std::cout << "interpolated '" << *field << "' from " << samples.points.size() << " points with "
            << id << " (" << (result.exact ? "exact" : "not exact") << ") onto " << grid.dims[0]
            << " x " << grid.dims[1] << " x " << grid.dims[2] << " points: " << *out << "\n"
            << "fit " << result.fit_seconds << " s, grid " << result.evaluate_seconds << " s\n";
  return kExitOk;
}

CommandRegistration registration(
    {"interpolate",
     "interpolate scattered samples from a CSV onto a grid (.vti) with an interpolator plugin",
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
