// A DXF drawing as collected from dxflib's callbacks: the entities we use,
// in their own coordinate systems, with the layer, handle and line that
// name them in messages. Plain data; dxf_flatten turns it into SDK data.
#pragma once

#include <adit/geometry.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace adit::dxf {

struct EntityTag {
  std::string type;    // "LWPOLYLINE", "LINE", ...
  std::string layer;
  std::string handle;  // group 5, may be empty
  std::size_t line = 0;  // line of the entity's "0" record in the file

  std::string describe() const;  // "LWPOLYLINE (handle 1F, layer Walls) at line 120"
};

struct DxfVertex {
  Vec3 point;                  // OCS for 2-D polylines, WCS otherwise
  double bulge = 0;
  int flags = 0;               // group 70 of VERTEX
  std::array<int, 4> face{};   // groups 71..74 of a polyface face record
};

// LWPOLYLINE and POLYLINE (2-D, 3-D, polyface mesh, polygon mesh).
struct DxfPolyline {
  EntityTag tag;
  int flags = 0;          // 1 closed, 8 3-D, 16 polygon mesh, 32 closed in N, 64 polyface
  unsigned m = 0, n = 0;  // mesh vertex counts (71, 72)
  double elevation = 0;   // 2-D: OCS z
  Vec3 extrusion{0, 0, 1};
  std::vector<DxfVertex> vertices;
};

struct DxfLine {
  EntityTag tag;
  Vec3 a, b;  // WCS
};

// ARC and CIRCLE (full == true), centre in the OCS of `extrusion`.
struct DxfArc {
  EntityTag tag;
  Vec3 centre;
  double radius = 0;
  double start_deg = 0, end_deg = 360;
  bool full = false;
  Vec3 extrusion{0, 0, 1};
};

// ELLIPSE: centre and major-axis end (relative to the centre) in WCS; the
// extrusion is the plane normal (see ellipse.h).
struct DxfEllipse {
  EntityTag tag;
  Vec3 centre, major;
  double ratio = 1;
  double start = 0, end = 0;  // parameters, radians
  Vec3 extrusion{0, 0, 1};
};

// SPLINE: control and fit points in WCS (the extrusion is only the normal
// of a planar spline and moves no point).
struct DxfSpline {
  EntityTag tag;
  int degree = 3;
  int flags = 0;  // 1 closed, 2 periodic, 4 rational, 8 planar, 16 linear
  std::vector<double> knots;
  std::vector<Vec3> control;
  std::vector<double> weights;  // one per control point
  std::vector<Vec3> fit;
  Vec3 start_tangent, end_tangent;  // zero when absent
};

// 3DFACE: corners in WCS; the fourth equals the third for a triangle.
struct DxfFace {
  EntityTag tag;
  std::array<Vec3, 4> corners;
};

struct DxfInsert {
  EntityTag tag;
  std::string block;
  Vec3 insertion;  // OCS
  Vec3 scale{1, 1, 1};
  double angle_deg = 0;
  int columns = 1, rows = 1;
  double column_spacing = 0, row_spacing = 0;
  Vec3 extrusion{0, 0, 1};
};

struct DxfEntities {
  std::vector<DxfPolyline> polylines;
  std::vector<DxfLine> lines;
  std::vector<DxfArc> arcs;
  std::vector<DxfEllipse> ellipses;
  std::vector<DxfSpline> splines;
  std::vector<DxfFace> faces;
  std::vector<DxfInsert> inserts;
};

struct DxfBlock {
  std::string name;
  Vec3 base;
  DxfEntities entities;
};

struct DxfDrawing {
  DxfEntities model_space;
  std::map<std::string, DxfBlock> blocks;
  int insunits = -1;  // $INSUNITS, -1 when absent
  std::map<std::string, std::size_t> skipped;  // entity type -> count not used
};

}  // namespace adit::dxf
