// Analysis > Line query: the values along a line between two points (a
// borehole or pillar-centre plot), evaluated by core::query_points, shown
// as a graph of one field against the distance along the line, and written
// as CSV (every field) or as a PNG picture of the graph.
#pragma once

#include "core/analysis/line_query.h"
#include "render/image.h"

#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

struct LineQueryState {
  bool open = false;  // the window
  double start[3] = {0, 0, 0}, end[3] = {1, 0, 0};
  int samples = 101;
  std::string field = "s1";                // a core::query_fields name
  std::optional<core::PointQuery> result;  // the last evaluation
  std::string csv_path = "line.csv", png_path = "line.png";
};

// About `target` round-number ticks (1, 2 or 5 times a power of ten) from
// lo to hi inclusive; lo < hi.
std::vector<double> round_ticks(double lo, double hi, int target = 5);
// The tick's label with the decimals its spacing needs ("0.5", "120").
std::string tick_label(double value, double step);

// The field's values along the line and their range over the points outside
// openings (NaN inside); false when no point has a value.
struct GraphData {
  std::vector<double> distance, value;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
};
std::optional<GraphData> graph_data(const core::PointQuery& query, const std::string& field);
// "s1 (MPa)"; the label of the graph's value axis.
std::string field_label(const std::string& field);

// The graph as a picture: white background, axes with round-number ticks
// and labels, the field's name and unit, the polyline (broken inside
// openings). Throws adit::Error when the field has no values on the line.
render::Image line_graph_image(const core::PointQuery& query, const std::string& field,
                               int width = 800, int height = 500);

}  // namespace adit::gui
