// `adit render MODEL|SURFACE_FILE -o pic.png`: a picture without any window
// (EGL surfaceless), for reports, servers and CI.
#include "arguments.h"
#include "command.h"
#include "terminal_progress.h"

#include "core/plugins/plugin_registry.h"
#include "render/document_loading.h"
#include "render/document_scene.h"
#include "render/offscreen_render.h"

#include <adit/error.h>

#include <filesystem>
#include <iostream>

namespace adit::cli {
namespace {

int parse_size(const std::optional<std::string>& text, int fallback, const char* what) {
  if (!text) return fallback;
  try {
    std::size_t used = 0;
    const int value = std::stoi(*text, &used);
    if (used == text->size() && value >= 16 && value <= 8192) return value;
  } catch (const std::exception&) {
  }
  throw UsageError(std::string(what) + " must be a whole number of pixels from 16 to 8192, not '" +
                   *text + "'");
}

int run_render(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--wireframe"}, {"-o", "--out", "--view", "--width", "--height", "--colour-map"});
  const std::string& input = arguments.required_positional(0, "MODEL or SURFACE_FILE");
  if (arguments.positional().size() > 1)
    throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::optional<std::string> out = arguments.option("-o");
  if (!out) out = arguments.option("--out");
  if (!out) throw UsageError("missing -o FILE.png");

  render::PictureOptions picture;
  picture.width = parse_size(arguments.option("--width"), picture.width, "--width");
  picture.height = parse_size(arguments.option("--height"), picture.height, "--height");
  if (auto view = arguments.option("--view")) {
    const auto preset = render::parse_view(*view);
    if (!preset) throw UsageError("unknown view '" + *view + "'; use plan, north, east, south, west or iso");
    picture.view = *preset;
  }
  render::SceneOptions scene_options;
  scene_options.wireframe = arguments.flag("--wireframe");
  if (auto map = arguments.option("--colour-map")) {
    const auto id = render::parse_colour_map(*map);
    if (!id) throw UsageError("unknown colour map '" + *map + "'");
    scene_options.colour_map = *id;
  }

  std::error_code error;
  if (!std::filesystem::is_regular_file(input, error)) {
    std::cerr << "adit render: cannot read " << input << "\n";
    return kExitUsage;
  }
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  core::Document document;
  {
    TerminalProgress progress;
    if (render::is_model_file(input)) {
      std::vector<std::string> warnings;
      render::open_model(input, registry, document, progress, &warnings);
      for (const std::string& w : warnings) std::cerr << "adit render: warning: " << w << "\n";
    } else {
      const ImportedData data = render::import_file(registry, input, "", progress);
      for (auto& [name, entity] : render::entities_from_import(input, "", data))
        document.add(name, std::move(entity));
    }
    progress.finish();
  }
  const render::Scene scene = render::scene_from_document(document, scene_options);
  if (scene.empty()) {
    std::cerr << "adit render: " << input << " holds nothing to draw\n";
    return kExitInvalidInput;
  }
  render::write_png(render::render_picture(scene, picture), *out);
  std::cout << "wrote " << *out << " (" << picture.width << "x" << picture.height << ", "
            << render::view_name(picture.view) << " view)\n";
  return kExitOk;
}

CommandRegistration registration(
    {"render", "draw a model or surface file into a PNG, without a display",
     "usage: adit render MODEL|SURFACE_FILE -o PIC.png [--view NAME] [--width W --height H]\n"
     "                   [--wireframe] [--colour-map NAME]\n\n"
     "Draws the excavations, polylines and datasets of a model (.adit), or what an\n"
     "importer reads from a file (OBJ, STL, OFF, ...), and writes a PNG. Uses EGL\n"
     "surfaceless rendering, so it needs no X display.\n\n"
     "  -o, --out FILE      the picture to write\n"
     "  --view NAME         plan (looking down, north up), north, east, south, west\n"
     "                      (looking towards that direction) or iso (default)\n"
     "  --width W           picture size in pixels (default 1280 x 800)\n"
     "  --height H\n"
     "  --wireframe         draw triangle edges over the surfaces\n"
     "  --colour-map NAME   viridis (default), plasma, inferno, coolwarm, jet\n\n"
     "Exit code 0 on success, 1 when there is nothing to draw, 2 on bad usage or\n"
     "unreadable input.\n",
     run_render});

}  // namespace
}  // namespace adit::cli
