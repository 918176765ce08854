// Host-side proxies for the six component interfaces. The registry hands
// out only these (PluginRegistry::create): each holds the plugin's object
// with its library (guarded_object.h), forwards every method through the
// plugin boundary, and wraps what a call returns (a solution, an
// interpolant, an envelope) in its own proxy (guarded_results.h).
#pragma once

#include "core/plugins/guarded_object.h"

#include <adit/component.h>
#include <adit/dataset_importer.h>
#include <adit/failure_criterion.h>
#include <adit/importer.h>
#include <adit/interpolator.h>
#include <adit/mesher.h>
#include <adit/solver.h>
#include <adit/visualizer.h>

#include <memory>
#include <string>
#include <vector>

namespace adit::core {

// What every component answers, forwarded.
template <class Interface>
class GuardedComponent : public Interface {
 public:
  GuardedComponent(std::unique_ptr<Interface> object, PluginLink link)
      : object_(std::move(object), std::move(link)) {}
  std::string id() const override { return object_.call("id", [](const Interface& c) { return c.id(); }); }
  std::string name() const override { return object_.call("name", [](const Interface& c) { return c.name(); }); }
  std::string description() const override {
    return object_.call("description", [](const Interface& c) { return c.description(); });
  }
  std::vector<ParamDesc> parameters() const override {
    return object_.call("parameters", [](const Interface& c) { return c.parameters(); });
  }

 protected:
  Guarded<Interface> object_;
};

class GuardedImporter final : public GuardedComponent<Importer> {
 public:
  using GuardedComponent::GuardedComponent;
  std::vector<std::string> extensions() const override;
  ImportedData read(const std::string& path, const ParamValues& params, Progress& progress) const override;
};

// A DatasetImporter's proxy (SDK 2.2), findable by dynamic_cast like the
// plugin's own object.
class GuardedDatasetImporter final : public GuardedComponent<DatasetImporter> {
 public:
  using GuardedComponent::GuardedComponent;
  std::vector<std::string> extensions() const override;
  ImportedData read(const std::string& path, const ParamValues& params, Progress& progress) const override;
  ImportedDataset read_dataset(const std::string& path, const ParamValues& params,
                               Progress& progress) const override;
};

class GuardedMesher final : public GuardedComponent<Mesher> {
 public:
  using GuardedComponent::GuardedComponent;
  TriangleSurface mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                       Progress& progress) const override;
};

class GuardedSolver final : public GuardedComponent<Solver> {
 public:
  using GuardedComponent::GuardedComponent;
  // A GuardedSolution; throws adit::Error when the plugin returns none.
  std::unique_ptr<Solution> solve(const SolveProblem& problem, const ParamValues& params,
                                  Progress& progress) const override;
};

class GuardedInterpolator final : public GuardedComponent<Interpolator> {
 public:
  using GuardedComponent::GuardedComponent;
  bool exact() const override;
  // A GuardedInterpolant; throws adit::Error when the plugin returns none.
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

class GuardedVisualizer final : public GuardedComponent<Visualizer> {
 public:
  using GuardedComponent::GuardedComponent;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
};

// A FieldVisualizer's proxy, so the host finds the interface by dynamic_cast
// on what the registry hands out, as on the plugin's own object.
class GuardedFieldVisualizer final : public GuardedComponent<FieldVisualizer> {
 public:
  using GuardedComponent::GuardedComponent;
  RenderGeometry build(const VisualInput& input, const ParamValues& params, Progress& progress) const override;
  RenderGeometry build(const VisualInput& input, const Solution& solution, const ParamValues& params,
                       Progress& progress) const override;
};

class GuardedCriterion final : public GuardedComponent<FailureCriterion> {
 public:
  using GuardedComponent::GuardedComponent;
  // A GuardedEnvelope; throws adit::Error when the plugin returns none.
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override;
};

// The proxy of `kind` around a new plugin object. Throws adit::Error when
// the object does not implement that kind's interface.
std::shared_ptr<Component> guard_component(Kind kind, std::unique_ptr<Component> object, PluginLink link);

}  // namespace adit::core
