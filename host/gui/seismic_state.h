// The desktop program's seismic controls, per event catalogue (a dataset
// whose point set has origin times and magnitudes or energies): the time
// window and its playback, and the density layer that follows the window
// and the magnitude range. How the events are drawn (colour, size, the
// filters themselves) lives in the viewport's scene options
// (render::EventDisplay), so the panel, the script and the picture agree.
// No ImGui here: seismic_panel.cpp draws it, tests drive it directly.
#pragma once

#include "core/document/entity.h"
#include "core/seismic/event_density.h"
#include "gui/density_job.h"
#include "render/event_layer.h"

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

class App;

struct EventPlayback {
  bool playing = false;
  double days_per_second = 1.0;  // how fast the window moves forward
  bool loop = true;              // at the end: back to the start, or stop
};

// A density dataset computed from the shown events: its grid is a model
// grid (by name) or a box around the catalogue with `cells` along its
// longest side.
struct DensityLayerSettings {
  bool enabled = false;
  core::seismic::DensityMethod method = core::seismic::DensityMethod::Count;
  core::seismic::DensityQuantity quantity = core::seismic::DensityQuantity::Events;
  std::string grid;  // "" = around the events
  int cells = 32;
};

struct CatalogueControls {
  EventPlayback playback;
  DensityLayerSettings density;
  std::unique_ptr<DensityJob> job = std::make_unique<DensityJob>();
  std::string density_error;  // the last computation's error, or ""
  double density_milliseconds = 0;
  std::size_t density_inside = 0;  // events the last density counted
  double density_total = 0;        // their count or energy
  std::string density_dataset;     // the dataset it wrote, "" for none
};

// The span of a catalogue's times and magnitudes (finite values only).
struct CatalogueSpan {
  std::optional<std::pair<double, double>> time, magnitude;
};
CatalogueSpan catalogue_span(const PointSet& events);

// Name of the density dataset computed from catalogue `dataset`.
std::string density_dataset_name(const std::string& dataset,
                                 core::seismic::DensityQuantity quantity);

class SeismicState {
 public:
  // Event catalogues of the document: (dataset name, its events).
  static std::vector<std::pair<std::string, const PointSet*>> catalogues(const App& app);

  CatalogueControls& controls(const std::string& dataset) { return controls_[dataset]; }
  // The viewport's display options of that catalogue (created from the defaults).
  static render::EventDisplay& display(App& app, const std::string& dataset);

  // After an edit of a catalogue's display or density settings: redraws,
  // and asks for its density again (off the GUI thread, coalesced).
  void changed(App& app, const std::string& dataset);
  // Moves playing windows on by `seconds` of wall time, takes finished
  // densities into the document.
  void tick(App& app, double seconds);
  // Each frame (App::tick): tick with the time since the last frame.
  void frame(App& app);
  // Until every density asked for is in the document (scripted runs).
  void finish(App& app);
  // The grid a catalogue's density uses: a model grid's box, or one around
  // the events. Throws adit::Error naming a model grid that is flat or gone.
  static core::GridSpec density_box(const App& app, const PointSet& events,
                                    const DensityLayerSettings& settings);

 private:
  void request_density(App& app, const std::string& dataset);
  void take(App& app, const std::string& dataset, CatalogueControls& controls,
            DensityOutcome outcome);
  std::map<std::string, CatalogueControls> controls_;
  std::optional<std::chrono::steady_clock::time_point> last_frame_;
};

}  // namespace adit::gui
