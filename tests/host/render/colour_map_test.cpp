#include "render/colour_map.h"

#include <catch2/catch.hpp>

using namespace adit::render;

TEST_CASE("viridis ends on its published end colours", "[colour_map]") {
  const ColourMap& viridis = colour_map(ColourMapId::Viridis);
  // matplotlib's viridis: #440154 at 0, #fde725 at 1 (8-bit rounding: 0.5/255).
  const float tolerance = 0.5f / 255.0f;
  CHECK(viridis.at(0.0f).r == Approx(68 / 255.0f).margin(tolerance));
  CHECK(viridis.at(0.0f).g == Approx(1 / 255.0f).margin(tolerance));
  CHECK(viridis.at(0.0f).b == Approx(84 / 255.0f).margin(tolerance));
  CHECK(viridis.at(1.0f).r == Approx(253 / 255.0f).margin(tolerance));
  CHECK(viridis.at(1.0f).g == Approx(231 / 255.0f).margin(tolerance));
  CHECK(viridis.at(1.0f).b == Approx(37 / 255.0f).margin(tolerance));
  // Out of range clamps to the ends.
  CHECK(viridis.at(-3.0f) == viridis.at(0.0f));
  CHECK(viridis.at(7.0f) == viridis.at(1.0f));
}

TEST_CASE("perceptually uniform maps rise monotonically in lightness", "[colour_map]") {
  for (ColourMapId id : all_colour_maps()) {
    const ColourMap& map = colour_map(id);
    if (!map.perceptually_uniform) continue;
    INFO(map.name);
    const std::vector<glm::vec3> samples = map.sample(256);
    float previous = cie_lightness(samples.front());
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const float lightness = cie_lightness(samples[i]);
      CHECK(lightness > previous);
      previous = lightness;
    }
    // The sequential maps span most of the lightness range (viridis goes
    // from L* about 16 to about 92): a dark and a light end.
    CHECK(cie_lightness(samples.back()) - cie_lightness(samples.front()) > 60.0f);
  }
}

TEST_CASE("lightness of black, white and mid grey", "[colour_map]") {
  CHECK(cie_lightness(glm::vec3(0.0f)) == Approx(0.0f).margin(1e-4));
  CHECK(cie_lightness(glm::vec3(1.0f)) == Approx(100.0f).margin(1e-3));
  // sRGB 119/255 is the grey of L* = 50 (a standard reference value).
  CHECK(cie_lightness(glm::vec3(119.0f / 255.0f)) == Approx(50.0f).margin(0.3));
}

TEST_CASE("colour maps are found by name", "[colour_map]") {
  CHECK(parse_colour_map("Viridis") == ColourMapId::Viridis);
  CHECK(parse_colour_map("coolwarm") == ColourMapId::CoolWarm);
  CHECK_FALSE(parse_colour_map("no-such-map").has_value());
  for (ColourMapId id : all_colour_maps()) CHECK(parse_colour_map(colour_map(id).name) == id);
}

TEST_CASE("coolwarm is diverging with a light middle", "[colour_map]") {
  const ColourMap& map = colour_map(ColourMapId::CoolWarm);
  const float middle = cie_lightness(map.at(0.5f));
  CHECK(middle > cie_lightness(map.at(0.0f)) + 20.0f);
  CHECK(middle > cie_lightness(map.at(1.0f)) + 20.0f);
  CHECK(map.at(0.0f).b > map.at(0.0f).r);  // cool (blue) low end
  CHECK(map.at(1.0f).r > map.at(1.0f).b);  // warm (red) high end
}
