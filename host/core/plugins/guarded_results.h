// Host-side proxies for the objects a plugin returns from a call (a solution,
// an interpolant, a failure envelope): each holds the plugin's object with
// its library (guarded_object.h) and forwards every method through the
// plugin boundary, so grid evaluation, strength factors and superposition
// can never call plugin code unguarded, nor outlive the library.
#pragma once

#include "core/plugins/guarded_object.h"

#include <adit/failure_criterion.h>
#include <adit/interpolator.h>
#include <adit/solution_store.h>
#include <adit/solver.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace adit::core {

// Forwards every Solution method; Interface is Solution or StorableSolution.
template <class Interface>
class SolutionProxy : public Interface {
 public:
  SolutionProxy(std::unique_ptr<Interface> solution, PluginLink link)
      : solution_(std::move(solution), std::move(link)) {}
  void set_field_stress(const FieldStress& field) override;
  std::vector<TriangleSurface> wall_results() const override;
  std::vector<PointResult> evaluate(const std::vector<Vec3>& points, Progress& progress) const override;
  SolveStats stats() const override;

 protected:
  Guarded<Interface> solution_;
};

extern template class SolutionProxy<Solution>;
extern template class SolutionProxy<StorableSolution>;

class GuardedSolution final : public SolutionProxy<Solution> {
 public:
  using SolutionProxy::SolutionProxy;
};

// A StorableSolution's proxy (SDK 2.2), findable by dynamic_cast like the
// plugin's own object, so the host can keep it (core/analysis/kept_results.h).
class GuardedStorableSolution final : public SolutionProxy<StorableSolution> {
 public:
  using SolutionProxy::SolutionProxy;
  void save(const std::string& path, Progress& progress) const override;
};

// The proxy of the solution's own form: GuardedStorableSolution for a
// StorableSolution, else GuardedSolution.
std::unique_ptr<Solution> guard_solution(std::unique_ptr<Solution> solution, PluginLink link);

class GuardedInterpolant final : public Interpolant {
 public:
  GuardedInterpolant(std::unique_ptr<Interpolant> interpolant, PluginLink link);
  double value(const Vec3& point) const override;

 private:
  Guarded<Interpolant> interpolant_;
};

// Every virtual of FailureEnvelope is forwarded, so a criterion's own
// override is what runs (a virtual added to the SDK interface must be added
// here too). Interface is FailureEnvelope or PolyaxialEnvelope.
template <class Interface>
class EnvelopeProxy : public Interface {
 public:
  EnvelopeProxy(std::unique_ptr<Interface> envelope, PluginLink link)
      : envelope_(std::move(envelope), std::move(link)) {}
  double sigma1_at_failure(double sigma3) const override {
    return envelope_.call("sigma1_at_failure", [&](const Interface& e) { return e.sigma1_at_failure(sigma3); });
  }
  std::optional<double> max_shear_at_mean(double mean_stress) const override {
    return envelope_.call("max_shear_at_mean", [&](const Interface& e) { return e.max_shear_at_mean(mean_stress); });
  }

 protected:
  Guarded<Interface> envelope_;
};

using GuardedEnvelope = EnvelopeProxy<FailureEnvelope>;

// Keeps the polyaxial type the host looks for (dynamic_cast), so sigma2
// still reaches the criterion through the proxy.
class GuardedPolyaxialEnvelope final : public EnvelopeProxy<PolyaxialEnvelope> {
 public:
  using EnvelopeProxy::EnvelopeProxy;
  double failure_margin(double sigma1, double sigma2, double sigma3) const override;
};

// The proxy of the envelope's own form: GuardedPolyaxialEnvelope for a
// PolyaxialEnvelope, else GuardedEnvelope.
std::unique_ptr<FailureEnvelope> guard_envelope(std::unique_ptr<FailureEnvelope> envelope, PluginLink link);

}  // namespace adit::core
