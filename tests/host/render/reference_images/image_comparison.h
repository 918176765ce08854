// Compares a rendered picture with its stored reference PNG under a stated
// tolerance, checks it is not blank, and on failure writes the actual
// picture and a difference image for a person to look at.
#pragma once

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace adit::render::reference {

struct Rgba {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, top row first
  const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 4]; }
};

// Empty (width 0) when the file is missing or unreadable.
inline Rgba load_png(const std::string& path) {
  Rgba image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
  if (!data) return Rgba{};
  image.pixels.assign(data, data + std::size_t(image.width) * image.height * 4);
  stbi_image_free(data);
  return image;
}

inline bool save_png(const Rgba& image, const std::string& path) {
  return stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(),
                        image.width * 4) != 0;
}

// Tolerance. llvmpipe gives the same bytes for the same Mesa build, so on
// one machine the difference is zero. Across Mesa patch versions and
// FreeType builds, edges move by a pixel (antialiasing, rasterisation
// rules, font hinting of the colour-bar and triad labels) while flat
// shading stays within a level or two. Hence: a pixel "differs" when any
// RGB channel is off by more than 16 of 255 levels (well above dither /
// rounding noise, well below a change of colour band or lighting); under
// 1% of the pixels may differ (a one-pixel shift of every outline in a
// 320x200 picture is ~0.5%), and the mean absolute channel difference
// must stay under 2 levels (a camera turned by a few degrees or a wrong
// colour map moves whole areas and gives far more).
constexpr int kDifferingLevel = 16;
constexpr double kMaxDifferingFraction = 0.01;
constexpr double kMaxMeanDifference = 2.0;
// Not blank: at least 5% of the picture differs by more than 40 levels
// from the background at its row (a vertical gradient, sampled at the left
// edge, which the pictures keep clear). Every reference scene covers far
// more than that.
constexpr int kObjectLevel = 40;
constexpr double kMinObjectFraction = 0.05;

struct Comparison {
  bool same_size = false;
  double differing_fraction = 1, mean_difference = 255, object_fraction = 0;
  bool passed() const {
    return same_size && differing_fraction < kMaxDifferingFraction &&
           mean_difference < kMaxMeanDifference && object_fraction > kMinObjectFraction;
  }
  std::string describe() const {
    std::ostringstream out;
    if (!same_size) return "picture size differs from the reference (or the reference is missing)";
    out << "differing pixels " << differing_fraction * 100 << "% (limit " << kMaxDifferingFraction * 100
        << "%), mean channel difference " << mean_difference << " levels (limit " << kMaxMeanDifference
        << "), object coverage " << object_fraction * 100 << "% (minimum " << kMinObjectFraction * 100
        << "%)";
    return out.str();
  }
};

inline double object_fraction(const Rgba& image) {
  long count = 0;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* background = image.at(1, y);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      for (int k = 0; k < 3; ++k)
        if (std::abs(p[k] - background[k]) > kObjectLevel) {
          ++count;
          break;
        }
    }
  }
  return image.pixels.empty() ? 0 : double(count) / (double(image.width) * image.height);
}

// `difference` gets, per pixel, 4x the largest channel difference in grey,
// with differing pixels in red; left empty when the sizes differ.
inline Comparison compare(const Rgba& actual, const Rgba& expected, Rgba* difference = nullptr) {
  Comparison c;
  c.object_fraction = object_fraction(actual);
  c.same_size = actual.width > 0 && actual.width == expected.width && actual.height == expected.height;
  if (!c.same_size) return c;
  if (difference) *difference = Rgba{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size())};
  long differing = 0;
  double total = 0;
  for (std::size_t i = 0; i < actual.pixels.size(); i += 4) {
    int largest = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(actual.pixels[i + k] - expected.pixels[i + k]);
      total += d;
      largest = std::max(largest, d);
    }
    if (largest > kDifferingLevel) ++differing;
    if (difference) {
      const auto grey = std::uint8_t(std::min(255, largest * 4));
      std::uint8_t* p = &difference->pixels[i];
      p[0] = largest > kDifferingLevel ? 255 : grey;
      p[1] = p[2] = largest > kDifferingLevel ? 0 : grey;
      p[3] = 255;
    }
  }
  const double pixels = double(actual.width) * actual.height;
  c.differing_fraction = differing / pixels;
  c.mean_difference = total / (3 * pixels);
  return c;
}

// Compares and, on failure, writes `<failure_stem>.actual.png` and
// `<failure_stem>.difference.png`; `report` gets the figures and where the
// files went. With ADIT_UPDATE_REFERENCE_IMAGES=1 in the environment the
// reference is overwritten instead (tools/update-reference-images.sh).
inline bool matches_reference(const Rgba& actual, const std::string& reference_path,
                              const std::string& failure_stem, std::string& report) {
  const char* update = std::getenv("ADIT_UPDATE_REFERENCE_IMAGES");
  if (update && std::string(update) == "1") {
    const bool saved = save_png(actual, reference_path);
    report = (saved ? "updated " : "could not write ") + reference_path;
    return saved && object_fraction(actual) > kMinObjectFraction;
  }
  Rgba difference;
  const Comparison c = compare(actual, load_png(reference_path), &difference);
  report = reference_path + ": " + c.describe();
  if (c.passed()) return true;
  save_png(actual, failure_stem + ".actual.png");
  report += "\n  actual picture: " + failure_stem + ".actual.png";
  if (!difference.pixels.empty() && save_png(difference, failure_stem + ".difference.png"))
    report += "\n  difference (red: over " + std::to_string(kDifferingLevel) + " levels): " + failure_stem +
              ".difference.png";
  return false;
}

}  // namespace adit::render::reference
