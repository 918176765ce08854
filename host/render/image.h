// An RGBA8 picture, top row first, and PNG files via stb.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace adit::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, top row first

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

// Throws adit::Error naming the file when it cannot be written or read.
void write_png(const Image& image, const std::string& path);
Image read_png(const std::string& path);

// From glReadPixels order (bottom row first) to Image order.
void flip_rows(Image& image);

}  // namespace adit::render
