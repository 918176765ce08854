#include "core/plugins/guarded_results.h"

#include <adit/error.h>

#include <utility>

namespace adit::core {

GuardedSolution::GuardedSolution(std::unique_ptr<Solution> solution, PluginLink link)
    : solution_(std::move(solution), std::move(link)) {}

void GuardedSolution::set_field_stress(const FieldStress& field) {
  solution_.call("set_field_stress", [&](Solution& s) { s.set_field_stress(field); });
}

std::vector<TriangleSurface> GuardedSolution::wall_results() const {
  return solution_.call("wall_results", [](const Solution& s) { return s.wall_results(); });
}

std::vector<PointResult> GuardedSolution::evaluate(const std::vector<Vec3>& points, Progress& progress) const {
  std::vector<PointResult> results =
      solution_.call("evaluate", [&](const Solution& s) { return s.evaluate(points, progress); });
  if (results.size() != points.size())
    throw Error("'" + solution_.component_id() + "' returned " + std::to_string(results.size()) +
                " results for " + std::to_string(points.size()) + " points");
  return results;
}

SolveStats GuardedSolution::stats() const {
  return solution_.call("stats", [](const Solution& s) { return s.stats(); });
}

GuardedInterpolant::GuardedInterpolant(std::unique_ptr<Interpolant> interpolant, PluginLink link)
    : interpolant_(std::move(interpolant), std::move(link)) {}

double GuardedInterpolant::value(const Vec3& point) const {
  return interpolant_.call("value", [&](const Interpolant& i) { return i.value(point); });
}

double GuardedPolyaxialEnvelope::failure_margin(double sigma1, double sigma2, double sigma3) const {
  return envelope_.call("failure_margin", [&](const PolyaxialEnvelope& e) { return e.failure_margin(sigma1, sigma2, sigma3); });
}

std::unique_ptr<FailureEnvelope> guard_envelope(std::unique_ptr<FailureEnvelope> envelope, PluginLink link) {
  if (auto* polyaxial = dynamic_cast<PolyaxialEnvelope*>(envelope.get())) {
    envelope.release();
    return std::make_unique<GuardedPolyaxialEnvelope>(std::unique_ptr<PolyaxialEnvelope>(polyaxial), std::move(link));
  }
  return std::make_unique<GuardedEnvelope>(std::move(envelope), std::move(link));
}

}  // namespace adit::core
