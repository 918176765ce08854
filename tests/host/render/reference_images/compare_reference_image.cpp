// Checks a PNG written by `adit render` against its stored reference:
//   compare_reference_image ACTUAL.png REFERENCE.png FAILURE_STEM
// Exit 0 when within the tolerance of image_comparison.h, 1 otherwise (the
// actual and difference pictures are then written under FAILURE_STEM).
#include "image_comparison.h"

#include <iostream>

int main(int argc, char** argv) {
  using namespace adit::render::reference;
  if (argc != 4) {
    std::cerr << "usage: compare_reference_image ACTUAL.png REFERENCE.png FAILURE_STEM\n";
    return 2;
  }
  const Rgba actual = load_png(argv[1]);
  if (actual.width == 0) {
    std::cerr << "cannot read picture '" << argv[1] << "'\n";
    return 1;
  }
  std::string report;
  const bool ok = matches_reference(actual, argv[2], argv[3], report);
  (ok ? std::cout : std::cerr) << report << "\n";
  return ok ? 0 : 1;
}
