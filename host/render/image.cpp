#include "render/image.h"

#include <adit/error.h>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace adit::render {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw Error("cannot write '" + path + "': the image is empty");
  // Written beside the target and renamed over it: a failed or cut-off
  // write leaves the old picture, never half a file.
  const std::string partial = path + ".partial";
  if (!stbi_write_png(partial.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    std::remove(partial.c_str());
    throw Error("cannot write '" + path + "'");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw Error("cannot write '" + path + "': the finished file could not replace it");
  }
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw Error("cannot read image '" + path + "': " + stbi_failure_reason());
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  return image;
}

void flip_rows(Image& image) {
  const std::size_t row = std::size_t(image.width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < image.height / 2; ++y) {
    std::uint8_t* a = &image.rgba[y * row];
    std::uint8_t* b = &image.rgba[(image.height - 1 - y) * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace adit::render
