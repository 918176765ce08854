// Analysis > Line query and File > Export results (app.h).
#include "gui/app.h"

#include "core/analysis/document_analysis.h"
#include "core/io/result_file_name.h"
#include "core/io/result_set.h"
#include "core/io/vtk_writer.h"
#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

namespace adit::gui {

bool App::run_line_query(std::function<void()> done) {
  if (!analysis_) {
    log.error("line query: there are no results (run the analysis first)");
    return false;
  }
  if (worker.busy()) return false;
  const Vec3 a{line_query.start[0], line_query.start[1], line_query.start[2]};
  const Vec3 b{line_query.end[0], line_query.end[1], line_query.end[2]};
  std::vector<Vec3> points;
  try {
    points = core::line_points(a, b, line_query.samples);
  } catch (const std::exception& e) {
    log.error(std::string("line query: ") + e.what());
    return false;
  }
  auto analysis = analysis_;
  std::shared_ptr<const core::MaterialStrength> strength = configured_strength();
  auto result = std::make_shared<core::PointQuery>();
  return worker.start(
      "Line query",
      [analysis, strength, result, points = std::move(points)](Progress& progress) mutable {
        *result = core::query_points(*analysis->solution, std::move(points), strength.get(),
                                     "the line query", progress);
        result->along_line = true;
      },
      [this, analysis, result, done = std::move(done)] {
        if (analysis != analysis_) return;  // a new solve or document since
        line_query.result = std::move(*result);
        log.info("line query: " + std::to_string(line_query.result->points.size()) +
                 " points evaluated");
        if (done) done();
      });
}

void App::write_line_query_csv(const std::string& csv_path) const {
  if (!line_query.result)
    throw Error("no line query to write to " + csv_path + " (press Evaluate first)");
  core::atomic_write(csv_path, core::query_csv(*line_query.result));
}

void App::write_line_query_png(const std::string& png_path, const std::string& field) const {
  if (!line_query.result)
    throw Error("no line query to write to " + png_path + " (press Evaluate first)");
  render::write_png(line_graph_image(*line_query.result, field), png_path);
}

namespace {

// The picked point and the values the viewport shows there, one a row.
std::string picked_csv(const Vec3& position, const std::optional<render::PointValues>& values) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "name,value\nx," << position.x << "\ny," << position.y << "\nz," << position.z << "\n";
  if (values)
    for (const auto& [name, value] : values->values) out << name << ',' << value << "\n";
  return out.str();
}

}  // namespace

void App::export_results(const std::string& folder) {
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, "results");
  if (id == core::kNoEntity)
    throw Error("no results to export to " + folder + " (run the analysis first)");
  const core::DatasetData& results = std::get<core::DatasetData>(document.at(id).data);
  SilentProgress progress;
  core::ResultSet set(folder, progress);
  core::ResultMetadata metadata;
  metadata.model_name = path.empty() ? "" : std::filesystem::path(path).filename().string();
  if (analysis_) metadata.solver_id = analysis_->solver_id;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  core::write_vtu(set.stage("walls.vtu"), results.surfaces, metadata);
  files.push_back("walls.vtu");
  for (std::size_t g = 0; g < results.grids.size(); ++g) {
    const std::string leaf = core::result_file_name(results.grids[g].name, g) + ".vti";
    core::write_vti(set.stage(leaf), results.grids[g], metadata);
    files.push_back(leaf);
  }
  if (const std::optional<render::PickHit>& pick = viewport.picked()) {
    core::atomic_write(set.stage("picked.csv"),
                       picked_csv(pick->position, viewport.picked_values()));
    files.push_back("picked.csv");
  }
  const nlohmann::ordered_json summary = {{"model", path}, {"files", files}};
  set.commit("export.json", summary.dump(2) + "\n");
  log.info("exported the results to " + folder);
}

}  // namespace adit::gui
