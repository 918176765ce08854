// Orbiting frame time of the powerhouse example on the software renderer
// (Mesa llvmpipe through EGL surfaceless): wall contours of sigma1, two
// cutting planes and an isosurface, drawn from 36 camera positions around
// the model. Prints the figures; the target is under 33 ms a frame.
//
// The desktop program on a software renderer draws a moving view at one
// sample per pixel and the still view it stops on at four (gui/
// motion_quality.h), so the orbit's figures are the one-sample rows; the
// four-sample rows are the still frame's cost.
//
//   bench_render [MODEL] [--width W --height H] [--picture FILE.png] [--spacing S]
//   bench_render --events N [--width W --height H] [--picture FILE.png] [--no-occlusion]
//
// --events N: instead of the model, N seismic events (a synthetic
// catalogue: 200 m cube, Gutenberg-Richter magnitudes with b = 1, 30 days)
// drawn as spheres sized and coloured by magnitude (impostors: a plain
// point under 1.5 px radius, else a sprite or quad shaded as the sphere);
// prints the time to build the event layer (what a time-window slider
// costs per move, half the window shown), the orbit's frame times and how
// many spheres a frame left out as hidden behind nearer ones
// (render/sphere_occlusion.h; --no-occlusion draws them all).
//
// Besides wall-clock frame times it prints the process CPU time per frame
// (all threads, llvmpipe's rasteriser threads included): on a machine
// shared with other work the wall clock measures the neighbours too.
// --spacing (default 3 m) sets the added grid's spacing; coarser is quicker
// to solve when profiling.
//
// A 3D grid around the caverns is added for the planes and the isosurface
// (the example itself only has a flat section).
#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/document_analysis.h"
#include "render/document_loading.h"
#include "render/document_scene.h"
#include "render/gl_engine.h"
#include "render/offscreen_context.h"
#include "render/visual_layers.h"

#include "core/model/grid_lattice.h"

#include <adit/error.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace adit;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// A box grid 8 m beyond the excavations' bounds, about `spacing` apart.
core::GridSpec grid_around(const core::Document& document, double spacing) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (core::EntityId id : document.ids(core::EntityKind::Excavation))
    for (Vec3 p : std::get<core::ExcavationData>(document.at(id).data).mesh.vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  const Vec3 margin{8, 8, 8};
  core::GridSpec spec;
  spec.name = "bench box";
  spec.origin = lo - margin;
  spec.size = hi - lo + 2.0 * margin;
  spec.cells = {int(spec.size.x / spacing), int(spec.size.y / spacing), int(spec.size.z / spacing)};
  return spec;
}

struct Run {
  int width, height, samples;
  double mean = 0, median = 0, worst = 0, cpu = 0;
  bool occlusion = true;  // hidden spheres left out (render/sphere_occlusion.h)
  double hidden = 0;      // spheres left out as hidden, per frame
};

// 36 frames orbiting the scene, each timed. Runs of one picture size and
// sample count take turns at each camera position (a fair comparison on a
// machine shared with other work); each says whether hidden spheres are
// left out.
void orbit(render::GlEngine& engine, render::SceneRenderer& renderer, const render::Scene& scene,
           const std::vector<Run*>& runs, const std::string& picture) {
  Run& first = *runs.front();
  engine.set_samples(first.samples);
  for (Run* run : runs) run->samples = engine.samples();
  render::FrameSettings frame;
  frame.width = first.width;
  frame.height = first.height;
  frame.camera.set_axes(scene.axes);
  frame.camera.set_view(render::ViewPreset::Iso);
  frame.camera.fit(renderer.bounds(scene), float(first.width) / float(first.height));
  renderer.draw(scene, frame);  // warm-up: framebuffer, shaders
  engine.finish();
  const int steps = 36;
  std::vector<std::vector<double>> frame_ms(runs.size());
  std::vector<double> cpu_ms(runs.size(), 0.0);
  for (int s = 0; s < steps; ++s) {
    frame.camera.orbit(2.0f * 3.14159265f / steps, 0.0f);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      engine.set_sphere_occlusion(runs[r]->occlusion);
      const auto tf = Clock::now();
      const double cf = process_cpu_ms();
      renderer.draw(scene, frame);
      engine.finish();
      frame_ms[r].push_back(ms_since(tf));
      cpu_ms[r] += process_cpu_ms() - cf;
      runs[r]->hidden += double(engine.hidden_spheres()) / steps;
      if (r == 0 && s == steps / 8 && !picture.empty()) render::write_png(engine.read_pixels(), picture);
    }
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<double>& ms = frame_ms[r];
    std::sort(ms.begin(), ms.end());
    runs[r]->mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
    runs[r]->median = ms[ms.size() / 2];
    runs[r]->worst = ms.back();
    runs[r]->cpu = cpu_ms[r] / steps;
  }
}

void print_run(const Run& run) {
  std::printf("%s %4dx%-4d %d sample%s: mean %6.1f ms, median %6.1f ms, worst %6.1f ms, CPU %6.1f ms (36 frames%s)\n",
              run.samples == 1 ? "orbit frame (moving)" : "still frame         ", run.width, run.height, run.samples,
              run.samples == 1 ? " " : "s", run.mean, run.median, run.worst, run.cpu,
              run.samples == 1 ? "; target < 33 ms" : "");
}

int events_bench(std::size_t count, int width, int height, const std::string& picture, bool occlusion) {
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::exponential_distribution<double> above(std::log(10.0));  // b = 1
  PointSet events;
  Field time{"time", FieldKind::Scalar, "s", {}}, magnitude{"magnitude", FieldKind::Scalar, "", {}};
  for (std::size_t i = 0; i < count; ++i) {
    // Clustered in a few blobs so some spheres overlap, as real seismicity does.
    const double blob = double(i % 5) * 40.0 - 80.0;
    events.positions.push_back({500000.0 + blob + 60.0 * (unit(random) - 0.5), 6000000.0 + 200.0 * (unit(random) - 0.5),
                                -800.0 + 200.0 * (unit(random) - 0.5)});
    time.values.push_back(1.77e9 + 30.0 * 86400.0 * unit(random));
    magnitude.values.push_back(-2.0 + above(random));
  }
  events.attributes.set(time);
  events.attributes.set(magnitude);
  core::Document document;
  core::DatasetData data;
  data.source_file = "synthetic";
  data.point_sets.push_back(events);
  document.add("events", std::move(data));

  render::SceneOptions options;
  options.events.defaults.filter.from = 1.77e9;
  options.events.defaults.filter.to = 1.77e9 + 15.0 * 86400.0;
  auto t0 = Clock::now();
  const int builds = 5;
  for (int b = 0; b < builds; ++b) render::scene_from_document(document, options);
  const double window_ms = ms_since(t0) / builds;
  options.events.defaults.filter = {};
  t0 = Clock::now();
  const render::Scene scene = render::scene_from_document(document, options);
  const double build_ms = ms_since(t0);

  auto context = render::create_egl_surfaceless_context();
  render::GlEngine engine;
  const bool occlude = occlusion && engine.sphere_occlusion();
  // Moving frames with and without leaving hidden spheres out, taking
  // turns frame by frame (multisampled still frames draw every sphere).
  std::vector<Run> runs;
  for (const auto& [w, h, samples] : {std::tuple{width, height, 4}, {width, height, 1}, {970, 620, 4}, {970, 620, 1}})
    for (const bool on : {true, false})
      if (on ? occlude && samples == 1 : true) {
        runs.push_back(Run{w, h, samples});
        runs.back().occlusion = on;
      }
  t0 = Clock::now();
  double upload_ms = 0;
  {
    render::SceneRenderer renderer(engine);
    renderer.upload(scene);
    engine.finish();
    upload_ms = ms_since(t0);
    for (std::size_t r = 0; r < runs.size();) {
      std::vector<Run*> turns{&runs[r++]};
      if (turns[0]->occlusion) turns.push_back(&runs[r++]);  // its pair without
      orbit(engine, renderer, scene, turns, turns[0] == &runs.front() ? picture : "");
    }
  }
  for (const std::string& e : engine.take_errors()) std::cerr << "bench_render: " << e << "\n";
  std::printf("events             %zu spheres, impostors (points, sprites or quads by size on screen)\n", count);
  std::printf("renderer           %s\n", render::GlEngine::driver_description().c_str());
  std::printf("event layer built  %.1f ms (all events), %.1f ms (a 15-day window, half of them)\n", build_ms,
              window_ms);
  std::printf("uploaded           %.1f ms\n", upload_ms);
  std::printf("hidden spheres     %s\n",
              occlude ? "left out in moving frames, compared frame by frame with drawing them"
                      : "drawn (--no-occlusion, or a hardware renderer)");
  for (const Run& run : runs) {
    print_run(run);
    if (run.occlusion)
      std::printf("  %.0f of %zu spheres left out as hidden a frame\n", run.hidden, count);
    else if (occlude && run.samples == 1)
      std::printf("  every sphere drawn (the frames above without leaving hidden ones out)\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model = std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse.adit";
  std::string picture;
  int width = 1280, height = 800;
  double spacing = 3.0;
  std::size_t events = 0;
  bool occlusion = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--events" && i + 1 < argc) {
      events = std::stoul(argv[++i]);
      continue;
    }
    if (arg == "--no-occlusion") occlusion = false;
    else if (arg == "--width" && i + 1 < argc) width = std::stoi(argv[++i]);
    else if (arg == "--height" && i + 1 < argc) height = std::stoi(argv[++i]);
    else if (arg == "--picture" && i + 1 < argc) picture = argv[++i];
    else if (arg == "--spacing" && i + 1 < argc) spacing = std::stod(argv[++i]);
    else model = arg;
  }
  try {
    if (events > 0) return events_bench(events, width, height, picture, occlusion);
    core::PluginRegistry registry(core::PluginRegistry::standard_folders());
    registry.rescan();
    core::Document document;
    SilentProgress progress;
    auto t0 = Clock::now();
    render::open_model(model, registry, document, progress);
    const core::GridSpec spec = grid_around(document, spacing);
    document.add(spec.name, core::GridData{spec, core::make_grid(spec)});
    const core::AnalysisRequest request = core::document_analysis_request(document);
    const core::SolvedAnalysis analysis = core::solve_analysis(registry, request, progress);
    const double solve_ms = ms_since(t0);
    t0 = Clock::now();
    core::store_results(document, core::analysis_results(*analysis.solution, request.grids, nullptr, progress));
    const double grid_ms = ms_since(t0);

    const double mid_y = spec.origin.y + 0.5 * spec.size.y;
    const double mid_x = spec.origin.x + 0.5 * spec.size.x;
    const char* layers[] = {
        "adit.visualizer.wall_contours:field=sigma1,count=10",
        "adit.visualizer.cutting_plane:orientation=east-west,grid=bench box,positions=",
        "adit.visualizer.cutting_plane:orientation=north-south,grid=bench box,positions=",
        "adit.visualizer.isosurface:field=sigma1,grid=bench box,values=22,opacity=0.45",
    };
    for (int l = 0; l < 4; ++l) {
      std::string text = layers[l];
      if (l == 1) text += std::to_string(mid_y);
      if (l == 2) text += std::to_string(mid_x);
      document.add("layer " + std::to_string(l + 1), render::layer_data(registry, render::parse_layer_spec(text)));
    }
    t0 = Clock::now();
    render::VisualLayerBuilder builder(registry);
    std::vector<std::string> errors;
    const render::Scene scene = render::scene_with_layers(document, builder, {}, errors);
    const double build_ms = ms_since(t0);
    for (const std::string& e : errors) std::cerr << "bench_render: " << e << "\n";
    std::size_t triangles = 0;
    for (const render::SceneLayer& layer : scene.layers) triangles += layer.mesh.indices.size() / 3;

    auto context = render::create_egl_surfaceless_context();
    render::GlEngine engine;
    // The full picture size, and the desktop program's viewport in its
    // default 1280 x 800 window; with and without 4x multisampling.
    // (samples() reports what the engine draws with; 1 is really one.)
    std::vector<Run> runs = {{width, height, 4}, {width, height, 1}, {970, 620, 4}, {970, 620, 1}};
    for (Run& run : runs) run.occlusion = engine.sphere_occlusion();
    {
      render::SceneRenderer renderer(engine);
      renderer.upload(scene);
      for (Run& run : runs) orbit(engine, renderer, scene, {&run}, &run == &runs.front() ? picture : "");
    }
    for (const std::string& e : engine.take_errors()) std::cerr << "bench_render: " << e << "\n";
    std::printf("model              %s\n", model.c_str());
    std::printf("renderer           %s\n", render::GlEngine::driver_description().c_str());
    std::printf("solve              %.0f ms (%zu wall nodes)\n", solve_ms, analysis.solution->stats().nodes);
    std::printf("grid results       %.0f ms (%d x %d x %d points)\n", grid_ms, spec.cells[0] + 1,
                spec.cells[1] + 1, spec.cells[2] + 1);
    std::printf("layers built       %.1f ms, %zu scene layers, %zu triangles\n", build_ms, scene.layers.size(),
                triangles);
    for (const Run& run : runs) print_run(run);
    return errors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "bench_render: " << e.what() << "\n";
    return 1;
  }
}
