#include "core/plugins/guarded_results.h"

#include <adit/error.h>

#include <utility>

namespace adit::core {

template <class Interface>
void SolutionProxy<Interface>::set_field_stress(const FieldStress& field) {
  solution_.call("set_field_stress", [&](Interface& s) { s.set_field_stress(field); });
}

template <class Interface>
std::vector<TriangleSurface> SolutionProxy<Interface>::wall_results() const {
  return solution_.call("wall_results", [](const Interface& s) { return s.wall_results(); });
}

template <class Interface>
std::vector<PointResult> SolutionProxy<Interface>::evaluate(const std::vector<Vec3>& points,
                                                            Progress& progress) const {
  std::vector<PointResult> results =
      solution_.call("evaluate", [&](const Interface& s) { return s.evaluate(points, progress); });
  if (results.size() != points.size())
    throw Error("'" + solution_.component_id() + "' returned " + std::to_string(results.size()) +
                " results for " + std::to_string(points.size()) + " points");
  return results;
}

template <class Interface>
SolveStats SolutionProxy<Interface>::stats() const {
  return solution_.call("stats", [](const Interface& s) { return s.stats(); });
}

template class SolutionProxy<Solution>;
template class SolutionProxy<StorableSolution>;

void GuardedStorableSolution::save(const std::string& path, Progress& progress) const {
  solution_.call("save", [&](const StorableSolution& s) { s.save(path, progress); });
}

std::unique_ptr<Solution> guard_solution(std::unique_ptr<Solution> solution, PluginLink link) {
  if (auto* storable = dynamic_cast<StorableSolution*>(solution.get())) {
    solution.release();
    return std::make_unique<GuardedStorableSolution>(std::unique_ptr<StorableSolution>(storable), std::move(link));
  }
  return std::make_unique<GuardedSolution>(std::move(solution), std::move(link));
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
