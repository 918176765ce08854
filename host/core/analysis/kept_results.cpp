#include "core/analysis/kept_results.h"

#include "core/analysis/grid_evaluation.h"
#include "core/analysis/results_fingerprint.h"
#include "core/io/grid_file.h"
#include "core/io/result_set.h"
#include "core/strength/strength_fields.h"

#include <adit/error.h>
#include <adit/solution_store.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>

namespace adit::core {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kRecordFormat = "adit kept results";
constexpr int kRecordVersion = 1;
constexpr const char* kSolutionLeaf = "solution.bin";

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot be read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json file_entry(const fs::path& path) {
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  return {{"file", path.filename().string()},
          {"bytes", bytes.size()},
          {"sha1", sha1_hex(bytes.data(), bytes.size())}};
}

// The file's bytes when they are what the record says, else throws naming it.
std::vector<std::uint8_t> checked_bytes(const fs::path& folder, const json& entry) {
  const fs::path path = folder / entry.at("file").get<std::string>();
  std::error_code error;
  if (!fs::exists(path, error)) throw Error(path.string() + " is missing");
  std::vector<std::uint8_t> bytes = read_bytes(path);
  const std::size_t expected = entry.at("bytes").get<std::size_t>();
  if (bytes.size() != expected)
    throw Error(path.string() + " is truncated or damaged (" + std::to_string(bytes.size()) +
                " bytes, " + kKeptRecordName + " says " + std::to_string(expected) + ")");
  if (sha1_hex(bytes.data(), bytes.size()) != entry.at("sha1").get<std::string>())
    throw Error(path.string() + " is damaged (its SHA-1 is not the one " + kKeptRecordName +
                " records)");
  return bytes;
}

json fingerprint_json(const ResultsFingerprint& f) {
  return {{"meshes", f.meshes},         {"material", f.material}, {"solver", f.solver},
          {"parameters", f.parameters}, {"plugin", f.plugin},     {"combined", f.combined()}};
}

ResultsFingerprint fingerprint_from(const json& j) {
  ResultsFingerprint f;
  f.meshes = j.at("meshes").get<std::string>();
  f.material = j.at("material").get<std::string>();
  f.solver = j.at("solver").get<std::string>();
  f.parameters = j.at("parameters").get<std::string>();
  f.plugin = j.at("plugin").get<std::string>();
  return f;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out;
}

void drop_strength_factor(FieldSet& set) {
  auto& f = set.fields;
  f.erase(std::remove_if(f.begin(), f.end(),
                         [](const Field& x) { return x.name == kStrengthFactorField; }),
          f.end());
}

KeptResults not_used(KeptResults::State state, std::string message) {
  KeptResults kept;
  kept.state = state;
  kept.message = std::move(message);
  return kept;
}

}  // namespace

bool kept_results_enabled() {
  const char* setting = std::getenv("ADIT_KEPT_RESULTS");
  return !setting || (std::string(setting) != "off" && std::string(setting) != "0");
}

fs::path kept_results_folder(const fs::path& model_path) {
  fs::path folder = model_path;
  folder += ".results";
  return folder;
}

KeptResults open_kept_results(const fs::path& folder, const PluginRegistry& registry,
                              const AnalysisRequest& request, const MaterialStrength* strength,
                              Progress& progress) {
  const fs::path record_path = folder / kKeptRecordName;
  std::error_code error;
  if (!fs::exists(record_path, error))
    return not_used(KeptResults::State::Missing, "no results kept in " + folder.string());
  const ResultsFingerprint now = results_fingerprint(request, registry);
  json record;
  try {
    const std::vector<std::uint8_t> bytes = read_bytes(record_path);
    record = json::parse(bytes.begin(), bytes.end());
    if (!record.is_object() || record.value("format", "") != kRecordFormat)
      throw Error(std::string("not an '") + kRecordFormat + "' record");
    if (record.at("version").get<int>() > kRecordVersion)
      throw Error("version " + std::to_string(record.at("version").get<int>()) +
                  " is newer than this program reads");
  } catch (const std::exception& e) {
    return not_used(KeptResults::State::Refused,
                    record_path.string() + " is not usable: " + e.what());
  }
  std::string solved_at;
  try {
    solved_at = record.at("solved").get<std::string>();
    const std::vector<std::string> changes =
        now.changes_since(fingerprint_from(record.at("fingerprint")));
    if (!changes.empty())
      return not_used(KeptResults::State::Stale,
                      "results in " + folder.string() + " are stale: " + joined(changes) +
                          " changed since they were solved (" + solved_at + ")");
  } catch (const std::exception& e) {
    return not_used(KeptResults::State::Refused,
                    record_path.string() + " is not usable: " + e.what());
  }
  const auto solver =
      std::dynamic_pointer_cast<StorableSolver>(registry.create<Solver>(request.solver_id));
  if (!solver)
    return not_used(KeptResults::State::NotKept,
                    "solver '" + request.solver_id + "' cannot restore a kept solution");

  KeptResults kept;
  try {
    checked_bytes(folder, record.at("solution"));
    const fs::path solution_path = folder / record.at("solution").at("file").get<std::string>();
    kept.solved.solution = solver->restore(solution_path.string(), request.problem.field_stress,
                                           request.solver_parameters, progress);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    return not_used(KeptResults::State::Refused,
                    "results in " + folder.string() + " not used: " + e.what());
  }
  kept.solved.solver_id = request.solver_id;
  kept.solved.field_stress = request.problem.field_stress;
  kept.results.surfaces = kept.solved.solution->wall_results();
  const std::string field_now = far_field_hash(request.problem.field_stress);
  const json grids = record.value("grids", json::array());
  for (Grid3D grid : request.grids) {
    progress.check();
    const std::string lattice = lattice_hash(grid);
    std::string why = "it was not kept";
    for (const json& entry : grids) {
      if (entry.value("lattice", "") != lattice) continue;
      if (entry.value("far_field", "") != field_now) {
        why = "the far field changed";
        break;
      }
      try {
        Grid3D stored = parse_grid_file(checked_bytes(folder, entry),
                                        (folder / entry.value("file", "")).string());
        if (lattice_hash(stored) != lattice) throw Error("its lattice is not the one recorded");
        grid = std::move(stored);
        why.clear();
      } catch (const std::exception& e) {
        why = e.what();
      }
      break;
    }
    if (!why.empty()) {
      kept.notes.push_back("grid '" + grid.name +
                           "' evaluated again from the kept solution: " + why);
      evaluate_grid(grid, *kept.solved.solution, progress);
    }
    kept.results.grids.push_back(std::move(grid));
  }
  if (strength) add_strength_factor(kept.results, *strength);
  kept.state = KeptResults::State::Current;
  kept.message = "using results from " + folder.string() + " (solved " + solved_at + ")";
  return kept;
}

std::string keep_results(const fs::path& folder, const PluginRegistry& registry,
                         const AnalysisRequest& request, const SolvedAnalysis& solved,
                         const DatasetData& results, Progress& progress) {
  const auto* storable = dynamic_cast<const StorableSolution*>(solved.solution.get());
  if (!storable) return "solver '" + solved.solver_id + "' cannot save its solution";
  const ResultsFingerprint fingerprint = results_fingerprint(request, registry);
  ResultSet set(folder, progress);
  const fs::path solution_path = set.stage(kSolutionLeaf);
  storable->save(solution_path.string(), progress);
  json record = {{"format", kRecordFormat},
                 {"version", kRecordVersion},
                 {"solved", utc_now()},
                 {"fingerprint", fingerprint_json(fingerprint)},
                 {"solution", file_entry(solution_path)}};
  const std::string field = far_field_hash(solved.field_stress);
  json grids = json::array();
  for (std::size_t g = 0; g < results.grids.size(); ++g) {
    Grid3D grid = results.grids[g];
    drop_strength_factor(grid.fields);  // computed again on opening, for the criterion of the day
    const fs::path path = set.stage("grid-" + std::to_string(g + 1) + ".cbor");
    const std::vector<std::uint8_t> bytes = grid_file_bytes(grid);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw Error(path.string() + ": cannot be written");
    json entry = file_entry(path);
    entry["name"] = grid.name;
    entry["lattice"] = lattice_hash(grid);
    entry["far_field"] = field;
    grids.push_back(std::move(entry));
  }
  record["grids"] = std::move(grids);
  set.commit(kKeptRecordName, record.dump(2) + "\n");
  // Grid files of an earlier set with more grids.
  std::error_code error;
  for (std::size_t g = results.grids.size() + 1;
       fs::remove(folder / ("grid-" + std::to_string(g) + ".cbor"), error); ++g) {
  }
  return {};
}

}  // namespace adit::core
