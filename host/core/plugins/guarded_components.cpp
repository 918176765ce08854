#include "core/plugins/guarded_components.h"

#include "core/plugins/guarded_results.h"
#include "core/plugins/guarded_storable_solver.h"

#include <adit/error.h>

#include <utility>

namespace adit::core {

std::vector<std::string> GuardedImporter::extensions() const {
  return object_.call("extensions", [](const Importer& i) { return i.extensions(); });
}

ImportedData GuardedImporter::read(const std::string& path, const ParamValues& params, Progress& progress) const {
  return object_.call("read", [&](const Importer& i) { return i.read(path, params, progress); });
}

std::vector<std::string> GuardedDatasetImporter::extensions() const {
  return object_.call("extensions", [](const DatasetImporter& i) { return i.extensions(); });
}

ImportedData GuardedDatasetImporter::read(const std::string& path, const ParamValues& params,
                                          Progress& progress) const {
  return object_.call("read", [&](const DatasetImporter& i) { return i.read(path, params, progress); });
}

ImportedDataset GuardedDatasetImporter::read_dataset(const std::string& path, const ParamValues& params,
                                                     Progress& progress) const {
  return object_.call("read_dataset",
                      [&](const DatasetImporter& i) { return i.read_dataset(path, params, progress); });
}

TriangleSurface GuardedMesher::mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                                    Progress& progress) const {
  return object_.call("mesh", [&](const Mesher& m) { return m.mesh(inputs, params, progress); });
}

std::unique_ptr<Solution> GuardedSolver::solve(const SolveProblem& problem, const ParamValues& params,
                                               Progress& progress) const {
  std::unique_ptr<Solution> solution =
      object_.call("solve", [&](const Solver& s) { return s.solve(problem, params, progress); });
  if (!solution) throw Error("solver '" + object_.component_id() + "' returned no solution");
  return guard_solution(std::move(solution), object_.link());
}

bool GuardedInterpolator::exact() const {
  return object_.call("exact", [](const Interpolator& i) { return i.exact(); });
}

std::unique_ptr<Interpolant> GuardedInterpolator::fit(const std::vector<Vec3>& points,
                                                      const std::vector<double>& values,
                                                      const ParamValues& params, Progress& progress) const {
  std::unique_ptr<Interpolant> interpolant =
      object_.call("fit", [&](const Interpolator& i) { return i.fit(points, values, params, progress); });
  if (!interpolant) throw Error("interpolator '" + object_.component_id() + "' returned no interpolant");
  return std::make_unique<GuardedInterpolant>(std::move(interpolant), object_.link());
}

RenderGeometry GuardedVisualizer::build(const VisualInput& input, const ParamValues& params,
                                        Progress& progress) const {
  return object_.call("build", [&](const Visualizer& v) { return v.build(input, params, progress); });
}

RenderGeometry GuardedFieldVisualizer::build(const VisualInput& input, const ParamValues& params,
                                             Progress& progress) const {
  return object_.call("build", [&](const FieldVisualizer& v) { return v.build(input, params, progress); });
}

RenderGeometry GuardedFieldVisualizer::build(const VisualInput& input, const Solution& solution,
                                             const ParamValues& params, Progress& progress) const {
  return object_.call("build", [&](const FieldVisualizer& v) { return v.build(input, solution, params, progress); });
}

std::unique_ptr<FailureEnvelope> GuardedCriterion::configure(const ParamValues& params) const {
  std::unique_ptr<FailureEnvelope> envelope =
      object_.call("configure", [&](const FailureCriterion& c) { return c.configure(params); });
  if (!envelope) throw Error("failure criterion '" + object_.component_id() + "' returned no envelope");
  return guard_envelope(std::move(envelope), object_.link());
}

namespace {

// Ownership moves to the proxy only once the cast is known to succeed.
template <class Proxy, class Interface>
std::shared_ptr<Component> make_proxy(std::unique_ptr<Component>& object, PluginLink& link) {
  auto* typed = dynamic_cast<Interface*>(object.get());
  if (!typed) return nullptr;
  object.release();
  return std::make_shared<Proxy>(std::unique_ptr<Interface>(typed), std::move(link));
}

}  // namespace

std::shared_ptr<Component> guard_component(Kind kind, std::unique_ptr<Component> object, PluginLink link) {
  const std::string id = link.component_id;
  std::shared_ptr<Component> proxy;
  switch (kind) {
    case Kind::Importer:
      proxy = make_proxy<GuardedDatasetImporter, DatasetImporter>(object, link);
      if (!proxy) proxy = make_proxy<GuardedImporter, Importer>(object, link);
      break;
    case Kind::Mesher: proxy = make_proxy<GuardedMesher, Mesher>(object, link); break;
    case Kind::Solver:
      proxy = make_proxy<GuardedStorableSolver, StorableSolver>(object, link);
      if (!proxy) proxy = make_proxy<GuardedSolver, Solver>(object, link);
      break;
    case Kind::Interpolator: proxy = make_proxy<GuardedInterpolator, Interpolator>(object, link); break;
    case Kind::Visualizer:
      proxy = make_proxy<GuardedFieldVisualizer, FieldVisualizer>(object, link);
      if (!proxy) proxy = make_proxy<GuardedVisualizer, Visualizer>(object, link);
      break;
    case Kind::FailureCriterion: proxy = make_proxy<GuardedCriterion, FailureCriterion>(object, link); break;
  }
  if (!proxy) {
    // Destroyed while `link` still holds the library.
    object.reset();
    throw Error("'" + id + "' does not implement the " + kind_name(kind) + " interface");
  }
  return proxy;
}

}  // namespace adit::core
