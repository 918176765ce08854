// Fixed scenes drawn offscreen through EGL surfaceless (no X display) and
// compared with stored reference pictures in expected/ under the tolerance
// stated in image_comparison.h. Regenerate them on purpose, after a change
// that is meant to alter the pictures, with tools/update-reference-images.sh.
#include "image_comparison.h"

#include "core/plugins/plugin_registry.h"
#include "render/document_loading.h"
#include "render/offscreen_render.h"
#include "render/scene.h"

#include <adit/progress.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace adit;
using namespace adit::render;

namespace {

const std::string kExpected = ADIT_SOURCE_DIR "/tests/host/render/reference_images/expected/";
const std::string kFailures = ADIT_BINARY_DIR "/tests/reference_images_";

reference::Rgba as_rgba(const Image& image) { return {image.width, image.height, image.rgba}; }

void check_against_reference(const Image& image, const std::string& name) {
  std::string report;
  const bool ok = reference::matches_reference(as_rgba(image), kExpected + name + ".png", kFailures + name, report);
  INFO(report);
  CHECK(ok);
}

PictureOptions small_picture(ViewPreset view) {
  PictureOptions options;
  options.width = 320;
  options.height = 200;
  options.view = view;
  return options;
}

// A 6 x 6 m sheet bent as z = sin(x) cos(y), carrying z as its scalar.
TriangleSurface bent_sheet() {
  constexpr int n = 40;
  TriangleSurface sheet;
  sheet.name = "bent sheet";
  Field height{"height", FieldKind::Scalar, "m", {}};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -3.0 + 6.0 * i / n, y = -3.0 + 6.0 * j / n;
      sheet.vertices.push_back({x, y, std::sin(x) * std::cos(y)});
      height.values.push_back(sheet.vertices.back().z);
    }
  auto at = [](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      sheet.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      sheet.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  sheet.point_fields.set(height);
  return sheet;
}

}  // namespace

TEST_CASE("a lit icosphere from the examples matches its reference picture", "[egl][reference]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const ImportedData data =
      import_file(registry, ADIT_SOURCE_DIR "/assets/examples/surfaces/icosphere_2.obj", "", progress);
  REQUIRE(data.surfaces.size() == 1);
  Scene scene;
  scene.add_surface(merge_surfaces(data.surfaces, "icosphere"));
  check_against_reference(render_picture(scene, small_picture(ViewPreset::Iso)), "icosphere_iso");
}

TEST_CASE("per-vertex scalars through the default colour map, with its bar, match the reference",
          "[egl][reference]") {
  Scene scene;
  SceneLayer& layer = scene.add_surface(bent_sheet(), "height");
  layer.style.scalars = ScalarMapping{};  // the default map
  layer.style.scalars.min = -1.0f;
  layer.style.scalars.max = 1.0f;
  layer.style.scalars.bands = 8;
  scene.colour_bars = {ColourBar{layer.style.scalars, "height", "m"}};
  check_against_reference(render_picture(scene, small_picture(ViewPreset::Iso)), "scalar_sheet_iso");
}
