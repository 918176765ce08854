// The document's visual layers (a visualizer plugin id and its parameters)
// turned into scene layers: each visible layer's Visualizer::build runs on
// every dataset of the document, and its RenderGeometry joins the scene.
// Built geometry is kept per layer until its parameters or the datasets
// change, so sweeping one cutting plane rebuilds only that plane.
#pragma once

#include "core/document/document.h"
#include "core/plugins/plugin_registry.h"
#include "render/document_scene.h"
#include "render/scene.h"

#include <adit/visualizer.h>

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace adit::render {

// Every dataset's surfaces, grids and point sets.
VisualInput visual_input(const core::Document& document);

// "adit.visualizer.wall_contours:field=sigma1,count=8": the plugin id and its assignments.
// A comma-separated piece without '=' continues the previous value, so
// "adit.visualizer.cutting_plane:positions=0,10,20" gives positions=0,10,20. Throws
// adit::Error naming the text when the plugin id is missing.
struct LayerSpec {
  std::string plugin;
  std::vector<std::string> assignments;  // "name=value"
};
LayerSpec parse_layer_spec(const std::string& text);

// The plugin's default parameters with the assignments applied; throws
// adit::Error naming the parameter (or the unknown plugin).
core::VisualLayerData layer_data(const core::PluginRegistry& registry, const LayerSpec& spec);

// The range of plane positions (dot of the unit plane normal with a point,
// as the adit.visualizer.cutting_plane plugin measures them) that cross the layer's grid:
// the sweep slider's ends. nullopt when the document has no such grid or
// the orientation parameters make no plane.
std::optional<std::pair<double, double>> plane_sweep_range(const core::Document& document,
                                                           const ParamValues& params);

// True when a visible layer of this document draws the walls itself, so the
// results' raw wall surfaces need not be drawn as well.
bool layers_draw_walls(const core::Document& document);

class VisualLayerBuilder {
 public:
  explicit VisualLayerBuilder(const core::PluginRegistry& registry) : registry_(registry) {}

  // The solution the document's results came from, or null (results read
  // from files). A FieldVisualizer layer then gets it to evaluate the
  // stresses at its own points; every layer builds again when it changes.
  // The caller keeps the solution's far field that of the results, and
  // unsets it while the solution changes on another thread.
  void set_solution(std::shared_ptr<const Solution> solution) {
    if (solution == solution_) return;
    solution_ = std::move(solution);
    cache_.clear();
  }
  const Solution* solution() const { return solution_.get(); }
  // While a plane is swept (a slider held), layers build without the
  // solution: the grid version is fast enough to follow the slider. Every
  // layer builds again, with the solution, once the sweep stops.
  void set_sweeping(bool sweeping) {
    if (sweeping == sweeping_) return;
    sweeping_ = sweeping;
    if (!sweeping_ && solution_) cache_.clear();
  }

  // Call when datasets changed: every layer builds again.
  void inputs_changed() {
    cache_.clear();
    input_.reset();
  }
  // Adds each visible layer's geometry to the scene, in document order;
  // nothing (and no error) while the document has no dataset to show.
  // A layer that fails adds nothing; its message ("layer 'x' (plugin):
  // ...") is appended to errors when it was built, not again from cache.
  // Every field shown gets one colour range over the scene and one bar (with
  // a layer's 'count' intervals when in bands mode): a layer that contours
  // over a range it is given ("min" / "max" left automatic) is built again
  // over its field's shared range (colour_bars.h).
  void add_layers(Scene& scene, const core::Document& document, std::vector<std::string>& errors);
  // The datasets as the layers last read them (nullptr before any layer
  // was built or after the data changed), for tests.
  const VisualInput* cached_input() const { return input_ ? &*input_ : nullptr; }

 private:
  struct Built {
    core::VisualLayerData data;
    RenderGeometry geometry;  // over the layer's own range
    std::string error;
    bool follows_shared_range = false;  // its range parameters are automatic
    // Built again over the field's shared range, and that range.
    std::optional<RenderGeometry> shared;
    std::optional<std::pair<float, float>> shared_range;
  };
  RenderGeometry build_layer(const core::Document& document, const core::VisualLayerData& layer,
                             const ParamValues& parameters);
  // The datasets as visualizers read them, copied once per change of data
  // rather than once per rebuilt layer (a plane swept through a big grid
  // rebuilds many times a second), with the derived scalars the layers ask
  // for stored in it (viz::store_derived_scalar). `input_key_` (where each
  // dataset's arrays live) also notices datasets added, removed or replaced
  // through Document::set_data without a call to inputs_changed().
  const VisualInput& input_for(const core::Document& document, const ParamValues& layer_parameters);
  std::optional<VisualInput> input_;
  std::vector<const void*> input_key_;

  const core::PluginRegistry& registry_;
  std::shared_ptr<const Solution> solution_;
  bool sweeping_ = false;
  std::map<core::EntityId, Built> cache_;
};

// The whole picture of a document: scene_from_document with the results'
// walls left out when a layer draws them, then the visual layers.
Scene scene_with_layers(const core::Document& document, VisualLayerBuilder& builder,
                        const SceneOptions& options, std::vector<std::string>& errors);

}  // namespace adit::render
