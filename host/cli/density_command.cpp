// `adit density EVENTS --grid ORIGIN,SIZE,CELLS --method count|distribute
// [--energy] [--from T0 --to T1] [--magnitude MIN,MAX] -o OUT.vti`: event or
// energy density of a seismic catalogue (read by an importer plugin) on a
// grid, written as VTK image data (core/seismic/event_density.h).
#include "arguments.h"
#include "command.h"
#include "grid_argument.h"
#include "terminal_progress.h"

#include "core/io/vtk_writer.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"
#include "core/seismic/event_density.h"
#include "core/seismic/event_time.h"
#include "core/plugins/importer_candidates.h"

#include <adit/file_checks.h>
#include <adit/importer.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace adit::cli {
namespace {

std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& usage) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(usage);
    values.push_back(v);
  }
  if (values.size() != count) throw UsageError(usage);
  return values;
}

double time_option(const std::string& name, const std::string& text) {
  const std::optional<double> t = core::seismic::parse_time(text);
  if (!t)
    throw UsageError(name +
                     " needs a time like 2016-10-26T03:15:00 (UTC) or seconds since 1970, got '" +
                     text + "'");
  return *t;
}

int run_density(const std::vector<std::string>& args) {
  Arguments arguments(
      args, {"--energy"},
      {"--grid", "--method", "--from", "--to", "--magnitude", "--plugin", "--out", "-o"},
      {"--param"});
  const std::string& input = arguments.required_positional(0, "EVENTS");
  if (arguments.positional().size() > 1)
    throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  const std::optional<std::string> grid_text = arguments.option("--grid");
  if (!grid_text) throw UsageError("--grid ORIGIN,SIZE,CELLS is required");
  std::optional<std::string> out = arguments.option("--out");
  if (!out) out = arguments.option("-o");
  if (!out) throw UsageError("-o OUT.vti is required");
  const std::string method = arguments.option("--method").value_or("count");
  if (method != "count" && method != "distribute")
    throw UsageError("--method is count or distribute, got '" + method + "'");

  core::seismic::DensityOptions options;
  options.method = method == "count" ? core::seismic::DensityMethod::Count
                                     : core::seismic::DensityMethod::Distribute;
  options.quantity = arguments.flag("--energy") ? core::seismic::DensityQuantity::Energy
                                                : core::seismic::DensityQuantity::Events;
  if (const auto from = arguments.option("--from"))
    options.filter.from = time_option("--from", *from);
  if (const auto to = arguments.option("--to")) options.filter.to = time_option("--to", *to);
  if (options.filter.from && options.filter.to && *options.filter.to < *options.filter.from)
    throw UsageError("--to is before --from");
  if (const auto range = arguments.option("--magnitude")) {
    const std::vector<double> m =
        numbers(*range, 2, "--magnitude needs MIN,MAX, got '" + *range + "'");
    if (m[1] < m[0]) throw UsageError("--magnitude: MAX is below MIN");
    options.filter.min_magnitude = m[0];
    options.filter.max_magnitude = m[1];
  }
  const core::GridSpec box = parse_grid_argument(*grid_text, "density", false);

  if (const std::optional<std::string> problem = not_a_data_file(input)) {
    std::cerr << "adit density: " << input << ": " << *problem << "\n";
    return kExitUsage;
  }
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const std::vector<core::ComponentEntry> candidates =
      core::importer_candidates(registry, arguments.option("--plugin").value_or(""), input);
  core::ComponentEntry entry;

  core::seismic::DensityResult result;
  std::size_t events = 0;
  {
    TerminalProgress progress;  // Ctrl+C: exits 130 with nothing written
    const ImportedData data =
        core::read_with_first_accepting(candidates, input, [&](const core::ComponentEntry& candidate) {
          const ParamValues params =
              core::values_from_assignments(candidate.parameters, arguments.repeated("--param"));
          const std::shared_ptr<Importer> importer = registry.create<Importer>(candidate.id);
          ImportedData read = core::call_plugin(candidate.id, [&] { return importer->read(input, params, progress); });
          // Another importer of the extension may read events from it.
          if (read.point_sets.empty() && candidates.size() > 1) throw Error("read no events (no point set)");
          entry = candidate;
          return read;
        });
    if (data.point_sets.empty()) {
      progress.finish();
      std::cerr << "adit density: " << input << ": " << entry.id
                << " read no events (no point set)\n";
      return kExitInvalidInput;
    }
    PointSet all;
    for (const PointSet& set : data.point_sets) {  // one catalogue may come as several sets
      if (all.positions.empty()) {
        all = set;
        continue;
      }
      all.positions.insert(all.positions.end(), set.positions.begin(), set.positions.end());
      for (Field& f : all.attributes.fields) {
        const Field* other = set.attributes.find(f.name);
        std::vector<double> values =
            other ? other->values : std::vector<double>(set.positions.size(), NAN);
        f.values.insert(f.values.end(), values.begin(), values.end());
      }
    }
    events = all.positions.size();
    result = core::seismic::event_density(all, box, options, progress);
    progress.finish();
  }
  core::ResultMetadata metadata;
  metadata.model_name = input;
  metadata.solver_id = "event density (" + method + ")";
  metadata.solver_settings = {{"quantity", result.grid.name},
                              {"unit", core::seismic::density_unit(options.quantity)},
                              {"method", method},
                              {"events_inside", std::to_string(result.inside)},
                              {"events_outside", std::to_string(result.outside)},
                              {"events_filtered", std::to_string(result.filtered)},
                              {"events_without_energy", std::to_string(result.without_energy)},
                              {"cell_volume_m3", std::to_string(result.cell_volume)}};
  if (options.filter.from)
    metadata.solver_settings.emplace_back("from", core::seismic::format_time(*options.filter.from));
  if (options.filter.to)
    metadata.solver_settings.emplace_back("to", core::seismic::format_time(*options.filter.to));
  if (options.filter.min_magnitude)
    metadata.solver_settings.emplace_back("magnitude",
                                          std::to_string(*options.filter.min_magnitude) + "," +
                                              std::to_string(*options.filter.max_magnitude));
  core::write_vti(*out, result.grid, metadata);
  const bool energy = options.quantity == core::seismic::DensityQuantity::Energy;
  std::cout << result.grid.name << " (" << method << ") of " << events << " events from " << input
            << " onto " << result.grid.dims[0] << " x " << result.grid.dims[1] << " x "
            << result.grid.dims[2] << " points: " << *out << "\n"
            << "inside " << result.inside << ", outside the grid " << result.outside
            << ", left out by the filters " << result.filtered
            << (energy ? ", without an energy " + std::to_string(result.without_energy) : "")
            << "; total " << result.total << (energy ? " J" : " events")
            << " (sum of density x cell volume " << result.cell_volume << " m^3)\n";
  return kExitOk;
}

CommandRegistration registration(
    {"density", "event or energy density of a seismic catalogue on a grid (.vti)",
     "usage: adit density EVENTS --grid ORIGIN,SIZE,CELLS -o OUT.vti [--method count|distribute]\n"
     "                    [--energy] [--from T0] [--to T1] [--magnitude MIN,MAX]\n"
     "                    [--plugin ID] [--param name=value]...\n\n"
     "Reads the events with the importer for EVENTS' extension (the catalogue importer\n"
     "for .csv; `adit import EVENTS` shows how its columns were mapped) and writes\n"
     "their density on a grid as VTK image data (ParaView opens it):\n"
     "  count       events in each cell / cell volume, at the cell centres\n"
     "              (nx x ny x nz points)\n"
     "  distribute  each event spread over the 8 vertices of its cell with inverse-\n"
     "              distance weights summing to one, / cell volume ((n+1)^3 points)\n"
     "Either way the sum of the density times the cell volume is the number of\n"
     "events inside the grid (or their energy in J with --energy). Events outside\n"
     "the grid are counted and reported.\n\n"
     "  --grid ORIGIN,SIZE,CELLS   ox,oy,oz,sx,sy,sz,nx,ny,nz: the box's corner and\n"
     "                        size in m and its cells per axis (each at least 1)\n"
     "  -o, --out OUT.vti     the grid file to write\n"
     "  --method M            count (default) or distribute\n"
     "  --energy              energy density (J/m^3) from the 'energy' attribute\n"
     "                        (events whose energy is NaN are left out and counted;\n"
     "                        catalogues with magnitude only: --param\n"
     "                        energy_from_magnitude=true)\n"
     "  --from T0, --to T1    time window, inclusive: 2016-10-26T03:15:00 (UTC) or\n"
     "                        seconds since 1970-01-01\n"
     "  --magnitude MIN,MAX   magnitude range, inclusive\n"
     "  --plugin ID           the importer to use\n"
     "  --param name=value    an importer parameter (repeatable), e.g. z_column=Depth\n\n"
     "Ctrl+C stops with exit code 130 and nothing written. Exit code 0 on success,\n"
     "1 when the file holds no events, 2 when the input cannot be read or on bad usage.\n",
     run_density});

}  // namespace
}  // namespace adit::cli
