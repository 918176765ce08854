// Strength factors in the App's analyses: with a Mohr-Coulomb criterion on
// the material, the results carry "strength_factor" on the walls and grids,
// equal to the closed form computed here from the results' own sigma1 and
// sigma3; a criterion edit recomputes them; a bad parameter is logged and the
// stresses still show.
#include "gui/app.h"
#include "app_test_home.h"

#include "core/document/commands.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCeiling = 1000.0;  // core::StrengthOptions' default

const core::DatasetData& results_of(const App& app) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, "results");
  REQUIRE(id != core::kNoEntity);
  return std::get<core::DatasetData>(app.document.at(id).data);
}

// Stress-ratio strength factor of Mohr-Coulomb without cutoff, written out
// independently of the host's code: SF = (q + k sigma3) / sigma1 with
// k = tan^2(45 + phi/2), q = 2c tan(45 + phi/2); beyond the apex
// sigma3 < -c cot(phi) SF = 0; with sigma1 <= 0 the shear ratio
// (c cos phi + mean sin phi) / S; capped at the ceiling.
double mohr_coulomb_sf(double c, double phi_deg, double s1, double s3) {
  const double phi = phi_deg * kPi / 180.0;
  const double t = std::tan(kPi / 4.0 + phi / 2.0);
  if (s3 < -c * std::cos(phi) / std::sin(phi)) return 0.0;
  double sf;
  if (s1 > 0.0) {
    sf = (2.0 * c * t + t * t * s3) / s1;
  } else {
    const double shear = (s1 - s3) / 2.0;
    sf = shear > 0.0 ? (c * std::cos(phi) + (s1 + s3) / 2.0 * std::sin(phi)) / shear : kCeiling;
  }
  return std::min(sf, kCeiling);
}

// Checks every value of a field set; returns how many were compared.
std::size_t check_field_set(const FieldSet& fields, double c, double phi, const std::vector<std::uint8_t>* mask) {
  const Field* s1 = fields.find("sigma1");
  const Field* s3 = fields.find("sigma3");
  const Field* sf = fields.find("strength_factor");
  REQUIRE(s1);
  REQUIRE(s3);
  REQUIRE(sf);
  REQUIRE(sf->values.size() == s1->values.size());
  std::size_t compared = 0;
  for (std::size_t i = 0; i < sf->values.size(); ++i) {
    if (mask && (*mask)[i]) {
      CHECK(std::isnan(sf->values[i]));  // inside the opening
      continue;
    }
    // sigma1/sigma3 are stored from the same principal-stress routine the
    // strength factor reads from the tensor: agreement to rounding, so a
    // relative 1e-9 (a failed formula is off by far more).
    const double expected = mohr_coulomb_sf(c, phi, s1->values[i], s3->values[i]);
    CHECK(sf->values[i] == Approx(expected).epsilon(1e-9).margin(1e-9));
    ++compared;
  }
  return compared;
}

std::size_t check_results(const App& app, double c, double phi) {
  const core::DatasetData& results = results_of(app);
  std::size_t compared = 0;
  REQUIRE_FALSE(results.surfaces.empty());
  for (const TriangleSurface& wall : results.surfaces) compared += check_field_set(wall.point_fields, c, phi, nullptr);
  REQUIRE_FALSE(results.grids.empty());
  for (const Grid3D& grid : results.grids) compared += check_field_set(grid.fields, c, phi, &grid.mask);
  return compared;
}

core::MaterialSpec with_criterion(core::MaterialSpec material, double c, double phi) {
  core::PluginChoice choice;
  choice.plugin = "adit.mohr_coulomb";  // by plugin id, as model files may name it
  choice.parameters.set("cohesion", c);
  choice.parameters.set("friction_angle", phi);
  material.criterion = choice;
  return material;
}

}  // namespace

TEST_CASE("an analysis with a Mohr-Coulomb material yields the closed-form strength factor", "[gui][strength]") {
  test::fresh_app_home("gui_strength_home");
  App app(test::quiet_options());
  REQUIRE(app.registry.find("adit.solver.bem"));  // built with the tests (add_dependencies)
  REQUIRE(app.registry.find("adit.failure_criterion.mohr_coulomb"));
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  const core::EntityId box = app.document.find_by_name(core::EntityKind::Grid, "box");
  if (box != core::kNoEntity) app.document.remove(box);
  app.undo_stack.push(
      std::make_unique<core::SetMaterialCommand>(with_criterion(app.document.settings().material, 5.0, 30.0)));

  app.run_analysis();
  app.worker.wait();
  REQUIRE(app.has_solution());
  CHECK(check_results(app, 5.0, 30.0) > 100);

  // A criterion edit: the strength factors follow without a new solve.
  app.undo_stack.push(
      std::make_unique<core::SetMaterialCommand>(with_criterion(app.document.settings().material, 2.0, 40.0)));
  app.tick();
  CHECK_FALSE(app.worker.busy());
  CHECK(check_results(app, 2.0, 40.0) > 100);

  // Far-field superposition: stresses and strength factors updated together.
  core::FieldStressSpec doubled = app.document.settings().field_stress;
  for (auto& p : doubled.principal) p.magnitude *= 2.0;
  for (double& c : doubled.components) c *= 2.0;
  app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(doubled));
  app.tick();
  app.worker.wait();
  app.tick();
  CHECK(check_results(app, 2.0, 40.0) > 100);

  // No strength at all is refused by the criterion: logged, stresses kept.
  app.undo_stack.push(
      std::make_unique<core::SetMaterialCommand>(with_criterion(app.document.settings().material, 0.0, 0.0)));
  app.log.clear();
  app.run_analysis();
  app.worker.wait();
  REQUIRE(app.has_solution());
  bool logged = false;
  for (const LogLine& line : app.log.lines())
    logged = logged || (line.level == LogLevel::Error && line.text.find("cohesion") != std::string::npos);
  CHECK(logged);
  const core::DatasetData& results = results_of(app);
  REQUIRE_FALSE(results.surfaces.empty());
  CHECK(results.surfaces.front().point_fields.find("sigma1"));
  CHECK_FALSE(results.surfaces.front().point_fields.find("strength_factor"));
}
