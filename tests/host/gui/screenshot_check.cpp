// gui_screenshot_check FILE.png [X0 X1 Y0 Y1]: exits 0 when the picture
// shows a model in the box (percent of the width and height), 1 otherwise
// (with the figures). The default box is the desktop program's viewport.
// The window is 1280 x 800 with the fixed layout of host/gui/layout.cpp:
// panels take the left 24% and the bottom 20%, the colour bar sits at the
// right edge and the axis triad in the viewport's bottom-left corner. The
// box checked, x 35%..80% and y 12%..60% of the window, is inside the
// viewport and clear of all of them.
#include "../render/picture_checks.h"

#include "render/image.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 6) {
    std::cerr << "usage: gui_screenshot_check FILE.png [X0 X1 Y0 Y1]\n";
    return 2;
  }
  int box[4] = {35, 80, 12, 60};
  for (int i = 0; argc == 6 && i < 4; ++i) box[i] = std::atoi(argv[2 + i]);
  try {
    const adit::render::Image image = adit::render::read_png(argv[1]);
    const int x0 = image.width * box[0] / 100, x1 = image.width * box[1] / 100;
    const int y0 = image.height * box[2] / 100, y1 = image.height * box[3] / 100;
    const auto c = adit::render::testing::coverage(image, x0, y0, x1, y1);
    // Box-relative centre of the object pixels.
    const double cx = (c.centre_x * image.width - x0) / (x1 - x0);
    const double cy = (c.centre_y * image.height - y0) / (y1 - y0);
    std::cout << argv[1] << ": " << image.width << "x" << image.height << ", object covers "
              << c.fraction * 100 << "% of the viewport box, centred at (" << cx << ", " << cy << ")\n";
    // A fitted model fills most of the viewport height; 5% of the box is far
    // below that and far above the few pixels of antialiased noise a blank
    // gradient gives (none: the background is sampled per row). The fit
    // centres the model; 0.25 of the box either way allows for its shape.
    const bool shown = c.fraction > 0.05;
    const bool centred = cx > 0.25 && cx < 0.75 && cy > 0.2 && cy < 0.8;
    if (!shown) std::cerr << "the viewport shows only background\n";
    if (shown && !centred) std::cerr << "the model is not centred in the viewport\n";
    return shown && centred ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
