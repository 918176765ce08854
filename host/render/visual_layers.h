// The document's visual layers (a visualizer plugin id and its parameters)
// turned into scene layers: each visible layer's Visualizer::build runs on
// every dataset of the document, and its RenderGeometry joins the scene.
// Built geometry is kept per layer until its parameters or the datasets
// change, so sweeping one cutting plane rebuilds only that plane. In the
// desktop program each build runs on a thread of its own (layer_build_job.h),
// so a visualizer that hangs leaves the window and the other layers alone.
#pragma once

#include "core/document/document.h"
#include "core/plugins/plugin_registry.h"
#include "render/document_scene.h"
#include "render/layer_build_job.h"
#include "render/scene.h"

#include <adit/visualizer.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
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

// How a layer's build stands (the visuals panel shows it).
enum class LayerBuildState {
  Idle,           // shown as last built, or failed
  Building,       // a build runs; the last finished one is shown meanwhile
  NotResponding,  // a build runs that has shown no progress for a while
};
struct LayerBuildStatus {
  LayerBuildState state = LayerBuildState::Idle;
  std::chrono::milliseconds running{0}, silent{0};
};

class VisualLayerBuilder {
 public:
  explicit VisualLayerBuilder(const core::PluginRegistry& registry) : registry_(registry) {}
  // Cancels running builds and waits up to a second for them; one that does
  // not return is left to itself.
  ~VisualLayerBuilder();
  VisualLayerBuilder(const VisualLayerBuilder&) = delete;
  VisualLayerBuilder& operator=(const VisualLayerBuilder&) = delete;

  // Off (the default): add_layers builds every layer before it returns (the
  // command line, tests). On (the desktop program): each build runs on a
  // thread of its own, add_layers waits for them at most `wait` in all and
  // otherwise shows each layer's last finished build; poll() says when to
  // build the scene again. A plane swept by a slider asks for a build per
  // frame: a layer runs one build at a time and only the newest request
  // waits behind it.
  void set_background(bool on, std::chrono::milliseconds wait = std::chrono::milliseconds(30)) {
    background_ = on;
    wait_ = wait;
  }
  // A build showing no progress for this long is reported as not responding.
  void set_silence_limit(std::chrono::milliseconds limit) { silence_limit_ = limit; }
  // How long unattended work (a picture) waits for a silent build before it
  // goes on without that layer.
  void set_patience(std::chrono::milliseconds patience) { patience_ = patience; }
  std::chrono::milliseconds patience() const { return patience_; }

  // The solution the document's results came from, or null (results read
  // from files). A FieldVisualizer layer then gets it to evaluate the
  // stresses at its own points; every layer builds again when it changes.
  // Builds that run keep using the one they started with: the caller
  // changes a solution (its far field) only while solution_in_use() is
  // false for it, after unsetting it here.
  void set_solution(std::shared_ptr<const Solution> solution) {
    if (solution == solution_) return;
    solution_ = std::move(solution);
    ++generation_;
  }
  const Solution* solution() const { return solution_.get(); }
  // A build still running (abandoned ones included) uses this solution.
  bool solution_in_use(const Solution* solution) const;
  // While a plane is swept (a slider held), layers build without the
  // solution: the grid version is fast enough to follow the slider. Every
  // layer builds again, with the solution, once the sweep stops.
  void set_sweeping(bool sweeping) { sweeping_ = sweeping; }

  // Call when datasets changed: every layer builds again.
  void inputs_changed() {
    ++generation_;
    input_.reset();
    input_fields_.clear();
  }
  // Adds each visible layer's geometry to the scene, in document order;
  // nothing (and no error) while the document has no dataset to show.
  // A layer that fails adds nothing; its message ("layer 'x' (plugin):
  // ...") is appended to errors once, when its build finished.
  // Every field shown gets one colour range over the scene and one bar (with
  // a layer's 'count' intervals when in bands mode): a layer that contours
  // over a range it is given ("min" / "max" left automatic) is built again
  // over its field's shared range (colour_bars.h).
  void add_layers(Scene& scene, const core::Document& document, std::vector<std::string>& errors);

  // Background builds, every frame: `finished` when one finished since the
  // last add_layers (build the scene again), and a message for each build
  // that has just become not responding.
  struct News {
    bool finished = false;
    std::vector<std::string> not_responding;
  };
  News poll();
  // A build runs (or finished, not yet shown) that has not been silent for
  // longer than the patience: a picture waits for it.
  bool building() const;
  // "layer 'x' (plugin)" for each build silent for longer than the patience.
  std::vector<std::string> stuck_layers() const;
  LayerBuildStatus status(core::EntityId layer) const;
  // Gives up on the layer's running build: the layer is marked failed
  // (nothing drawn) until its parameters or data change, and the thread is
  // left to itself. Returns the message, or "" when nothing ran.
  std::string abandon(core::EntityId layer);

  // The datasets as the layers last read them (nullptr before any layer
  // was built or after the data changed), for tests.
  const VisualInput* cached_input() const { return input_.get(); }

 private:
  // What a build is for: equal requests give equal geometry.
  struct Request {
    core::VisualLayerData data;
    int generation = 0;
    bool exact = false;                            // with the solution
    std::optional<std::pair<float, float>> range;  // built again over it when wider
  };
  static bool same_request(const Request& a, const Request& b);
  struct Built {
    Request request;
    LayerBuildOutcome outcome;
    bool reported = false;  // its error went to add_layers' errors
  };
  // One layer's builds: the last finished (drawn), the one running and the
  // newest request waiting for it.
  struct Slot {
    std::string name;  // "layer 'x' (plugin)", for messages
    std::optional<Built> shown;
    std::unique_ptr<LayerBuildJob> running;
    std::optional<Request> running_request;
    std::shared_ptr<const Solution> running_solution;
    std::optional<Request> waiting;
    std::optional<std::pair<float, float>> range_hint;  // the last shared range asked for
    bool said_not_responding = false;
    long started_in = 0;  // the add_layers call that started the running build
  };
  // Starts (or queues behind the running one) a build for `want` unless the
  // shown, running or waiting build is for it already.
  void ask(Slot& slot, const Request& want, const std::string& layer_name);
  void start(Slot& slot, const Request& want);
  // Moves a finished build into `shown` and starts the waiting one.
  void collect(Slot& slot);
  // Collects builds as they finish until none runs or the deadline passes.
  void settle(std::chrono::steady_clock::time_point deadline);
  // Its errors to add_layers' list, once.
  static void report(Built& built, std::vector<std::string>& errors);
  // A running build no longer wanted: cancelled, kept until it returns.
  void retire(Slot& slot);
  // The datasets as visualizers read them, copied once per change of data
  // rather than once per rebuilt layer (a plane swept through a big grid
  // rebuilds many times a second), with the derived scalars the layers ask
  // for stored in it (viz::store_derived_scalar). A build holds the copy it
  // started with; storing a scalar while one runs copies it first.
  // `input_key_` (where each dataset's arrays live) also notices datasets
  // added, removed or replaced through Document::set_data without a call to
  // inputs_changed().
  std::shared_ptr<const VisualInput> input_for(const core::Document& document,
                                               const ParamValues& layer_parameters);
  std::shared_ptr<VisualInput> input_;
  std::set<std::string> input_fields_;  // asked to be stored in input_ already
  std::vector<const void*> input_key_;
  const core::Document* document_ = nullptr;  // set during add_layers, for start()

  const core::PluginRegistry& registry_;
  std::shared_ptr<const Solution> solution_;
  bool sweeping_ = false;
  int generation_ = 0;
  long pass_ = 0;  // add_layers calls so far
  bool background_ = false;
  std::chrono::milliseconds wait_{30}, silence_limit_{3000}, patience_{60000};
  std::map<core::EntityId, Slot> slots_;
  struct Retired {
    std::unique_ptr<LayerBuildJob> job;
    std::shared_ptr<const Solution> solution;
  };
  std::vector<Retired> retired_;
};

// The whole picture of a document: scene_from_document with the results'
// walls left out when a layer draws them, then the visual layers.
Scene scene_with_layers(const core::Document& document, VisualLayerBuilder& builder,
                        const SceneOptions& options, std::vector<std::string>& errors);

}  // namespace adit::render
