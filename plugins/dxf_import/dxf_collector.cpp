#include "dxf_collector.h"

#include "binary_dxf.h"

#include <adit/error.h>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace adit::dxf {

std::string EntityTag::describe() const {
  std::string s = type.empty() ? "entity" : type;
  std::string inner;
  if (!handle.empty()) inner = "handle " + handle;
  if (!layer.empty()) inner += (inner.empty() ? "" : ", ") + std::string("layer ") + layer;
  if (!inner.empty()) s += " (" + inner + ")";
  if (line) s += " at line " + std::to_string(line);
  return s;
}

namespace {

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// What the raw group pairs of one entity record tell beyond dxflib's data.
struct RawRecord {
  std::string type;
  std::size_t line = 0;
  std::string handle;
  bool paper_space = false;
  int flags70 = 0;
  std::array<int, 4> face{};
  double z30 = 0, elevation38 = 0;
};

bool is_face_record(const RawRecord& r) {
  return r.type == "VERTEX" && (r.flags70 & 128) && !(r.flags70 & 64);
}

class Collector final : public DL_CreationAdapter {
 public:
  explicit Collector(std::string label) : label_(std::move(label)) {}

  DxfDrawing drawing;
  bool saw_section = false;

  // dxflib reports every pair, then dispatches the finished entity when the
  // next "0" arrives: so at a typed callback, `done_` is that entity's record.
  void processCodeValuePair(unsigned int code, const std::string& value) override {
    ++pairs_;
    if (code == 0) {
      done_ = std::move(current_);
      // dxflib drops polyface face records; they are taken from the pairs.
      if (open_ && is_face_record(done_)) {
        DxfVertex v;
        v.flags = done_.flags70;
        v.face = done_.face;
        polyline_.vertices.push_back(v);
      }
      current_ = RawRecord{};
      current_.type = value;
      current_.line = 2 * pairs_ - 1;  // code line of this pair, if one pair per two lines
      if (value == "SECTION") saw_section = true;
      return;
    }
    switch (code) {
      case 5: current_.handle = value.substr(0, 32); break;
      case 67: current_.paper_space = std::atoi(value.c_str()) == 1; break;
      case 70: current_.flags70 = std::atoi(value.c_str()); break;
      case 71: case 72: case 73: case 74: current_.face[code - 71] = std::atoi(value.c_str()); break;
      case 30: current_.z30 = std::strtod(value.c_str(), nullptr); break;
      case 38: current_.elevation38 = std::strtod(value.c_str(), nullptr); break;
      default: break;
    }
  }

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") drawing.insunits = value;
  }


  void addBlock(const DL_BlockData& data) override {
    close_polyline();
    close_spline();
    DxfBlock block;
    block.name = data.name;
    block.base = checked({data.bpx, data.bpy, data.bpz}, tag("BLOCK"));
    auto [it, inserted] = drawing.blocks.emplace(block.name, std::move(block));
    // a repeated definition is ignored, as CAD programs do
    block_ = inserted ? &it->second : &ignored_block_;
  }
  void endBlock() override {
    close_polyline();
    close_spline();
    block_ = nullptr;
  }

  void addPolyline(const DL_PolylineData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfPolyline p;
    p.tag = tag(done_.type == "LWPOLYLINE" ? "LWPOLYLINE" : "POLYLINE");
    p.flags = data.flags;
    p.m = data.m;
    p.n = data.n;
    p.elevation = p.tag.type == "LWPOLYLINE" ? done_.elevation38 : done_.z30;
    p.extrusion = extrusion(p.tag);
    if (!std::isfinite(p.elevation)) fail(p.tag, "elevation is not a finite number");
    polyline_ = std::move(p);
    open_ = true;
  }
  void addVertex(const DL_VertexData& data) override {
    if (!open_) return;  // a VERTEX outside a POLYLINE: nothing to attach it to
    if (done_.type == "VERTEX" && is_face_record(done_)) return;  // taken from the pairs
    DxfVertex v;
    v.point = checked({data.x, data.y, data.z}, polyline_.tag);
    v.bulge = data.bulge;
    if (!std::isfinite(v.bulge)) fail(polyline_.tag, "bulge is not a finite number");
    if (polyline_.tag.type == "POLYLINE" && done_.type == "VERTEX") {
      v.flags = done_.flags70;
      v.face = done_.face;
    }
    polyline_.vertices.push_back(v);
  }
  void endSequence() override { close_polyline(); }

  void addLine(const DL_LineData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfLine l;
    l.tag = tag("LINE");
    l.a = checked({data.x1, data.y1, data.z1}, l.tag);
    l.b = checked({data.x2, data.y2, data.z2}, l.tag);
    entities().lines.push_back(l);
  }
  void addArc(const DL_ArcData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfArc a;
    a.tag = tag("ARC");
    a.centre = checked({data.cx, data.cy, data.cz}, a.tag);
    a.radius = data.radius;
    a.start_deg = data.angle1;
    a.end_deg = data.angle2;
    a.extrusion = extrusion(a.tag);
    if (!std::isfinite(a.radius) || !std::isfinite(a.start_deg) || !std::isfinite(a.end_deg))
      fail(a.tag, "radius or angle is not a finite number");
    entities().arcs.push_back(a);
  }
  void addCircle(const DL_CircleData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfArc a;
    a.tag = tag("CIRCLE");
    a.centre = checked({data.cx, data.cy, data.cz}, a.tag);
    a.radius = data.radius;
    a.full = true;
    a.extrusion = extrusion(a.tag);
    if (!std::isfinite(a.radius)) fail(a.tag, "radius is not a finite number");
    entities().arcs.push_back(a);
  }
  void add3dFace(const DL_3dFaceData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfFace f;
    f.tag = tag("3DFACE");
    for (int k = 0; k < 4; ++k) f.corners[k] = checked({data.x[k], data.y[k], data.z[k]}, f.tag);
    entities().faces.push_back(f);
  }
  void addInsert(const DL_InsertData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfInsert i;
    i.tag = tag("INSERT");
    i.block = data.name;
    i.insertion = checked({data.ipx, data.ipy, data.ipz}, i.tag);
    i.scale = checked({data.sx, data.sy, data.sz}, i.tag);
    i.angle_deg = data.angle;
    i.columns = data.cols;
    i.rows = data.rows;
    i.column_spacing = data.colSp;
    i.row_spacing = data.rowSp;
    i.extrusion = extrusion(i.tag);
    if (!std::isfinite(i.angle_deg) || !std::isfinite(i.column_spacing) || !std::isfinite(i.row_spacing))
      fail(i.tag, "angle or spacing is not a finite number");
    entities().inserts.push_back(i);
  }

  void addEllipse(const DL_EllipseData& data) override {
    close_polyline();
    if (!keep()) return;
    DxfEllipse e;
    e.tag = tag("ELLIPSE");
    e.centre = checked({data.cx, data.cy, data.cz}, e.tag);
    e.major = checked({data.mx, data.my, data.mz}, e.tag);
    e.ratio = data.ratio;
    e.start = data.angle1;
    e.end = data.angle2;
    e.extrusion = extrusion(e.tag);
    if (!std::isfinite(e.ratio) || !std::isfinite(e.start) || !std::isfinite(e.end))
      fail(e.tag, "ratio or parameter is not a finite number");
    entities().ellipses.push_back(e);
  }
  // dxflib reports a SPLINE's header, then its control points, fit points
  // and knots, then endEntity().
  void addSpline(const DL_SplineData& data) override {
    close_polyline();
    close_spline();
    if (!keep()) return;
    DxfSpline s;
    s.tag = tag("SPLINE");
    // dxflib reads group 71 as int and stores it unsigned: -3 comes back as -3.
    s.degree = static_cast<int>(data.degree);
    s.flags = data.flags;
    s.start_tangent = checked({data.tangentStartX, data.tangentStartY, data.tangentStartZ}, s.tag);
    s.end_tangent = checked({data.tangentEndX, data.tangentEndY, data.tangentEndZ}, s.tag);
    spline_ = std::move(s);
    spline_open_ = true;
  }
  void addControlPoint(const DL_ControlPointData& data) override {
    if (!spline_open_) return;
    spline_.control.push_back(checked({data.x, data.y, data.z}, spline_.tag));
    if (!std::isfinite(data.w)) fail(spline_.tag, "weight is not a finite number");
    spline_.weights.push_back(data.w);
  }
  void addFitPoint(const DL_FitPointData& data) override {
    if (spline_open_) spline_.fit.push_back(checked({data.x, data.y, data.z}, spline_.tag));
  }
  void addKnot(const DL_KnotData& data) override {
    if (spline_open_) spline_.knots.push_back(data.k);
  }
  void endEntity() override { close_spline(); }

  // Entities we do not turn into geometry, counted for the warnings.
  void addPoint(const DL_PointData&) override { skip("POINT"); }
  void addSolid(const DL_SolidData&) override { skip("SOLID"); }
  void addTrace(const DL_TraceData&) override { skip("TRACE"); }
  void addHatch(const DL_HatchData&) override { skip("HATCH"); }
  void addXLine(const DL_XLineData&) override { skip("XLINE"); }
  void addRay(const DL_RayData&) override { skip("RAY"); }

  void finish() {
    close_polyline();
    close_spline();
  }

 private:
  [[noreturn]] void fail(const EntityTag& t, const std::string& message) const {
    throw Error(label_ + ": " + t.describe() + ": " + message);
  }
  Vec3 checked(Vec3 p, const EntityTag& t) const {
    if (!finite(p)) fail(t, "coordinate is not a finite number");
    return p;
  }
  EntityTag tag(const std::string& type) {
    EntityTag t;
    t.type = type;
    t.layer = getAttributes().getLayer();
    t.handle = done_.handle;
    t.line = done_.line;
    return t;
  }
  Vec3 extrusion(const EntityTag& t) {
    const DL_Extrusion* e = getExtrusion();
    if (!e || !e->getDirection()) return {0, 0, 1};
    const double* d = e->getDirection();
    Vec3 n = checked({d[0], d[1], d[2]}, t);
    if (dot(n, n) == 0) fail(t, "extrusion direction is zero");
    return n;
  }
  // Paper-space entities (group 67 = 1) are layout decoration, not model.
  bool keep() const { return !(done_.paper_space && block_ == nullptr); }
  DxfEntities& entities() { return block_ ? block_->entities : drawing.model_space; }
  void skip(const std::string& type) {
    close_polyline();
    ++drawing.skipped[type];
  }
  void close_polyline() {
    if (!open_) return;
    open_ = false;
    entities().polylines.push_back(std::move(polyline_));
    polyline_ = DxfPolyline{};
  }

  void close_spline() {
    if (!spline_open_) return;
    spline_open_ = false;
    entities().splines.push_back(std::move(spline_));
    spline_ = DxfSpline{};
  }

  std::string label_;
  std::size_t pairs_ = 0;
  RawRecord current_, done_;
  DxfBlock* block_ = nullptr;
  DxfBlock ignored_block_;
  DxfPolyline polyline_;
  bool open_ = false;
  DxfSpline spline_;
  bool spline_open_ = false;
};

// dxflib allocates an LWPOLYLINE's vertex arrays from its declared count
// (group 90), and a SPLINE's knot, control and fit point arrays from theirs
// (72, 73, 74), before reading any of them, so a forged count would ask for
// gigabytes. A vertex or point takes at least 8 bytes of text (two "10"/"20"
// pairs), a knot at least 4 (one "40" pair), so a count beyond the file's
// size / 8 (or / 4) cannot be true: refuse it here.
void refuse_impossible_counts(const std::string& label, const std::string& text) {
  const long long point_limit = static_cast<long long>(text.size() / 8) + 1;
  const long long knot_limit = static_cast<long long>(text.size() / 4) + 1;
  std::size_t pos = 0, line = 0;
  std::string entity;
  auto next_line = [&](std::string& out) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    out.assign(text, pos, end - pos);
    pos = end + 1;
    ++line;
    return true;
  };
  std::string code_text, value;
  while (next_line(code_text) && next_line(value)) {
    const long code = std::strtol(code_text.c_str(), nullptr, 10);
    std::size_t first = value.find_first_not_of(" \t\r");
    std::size_t last = value.find_last_not_of(" \t\r");
    const std::string trimmed = first == std::string::npos ? "" : value.substr(first, last - first + 1);
    if (code == 0) {
      entity = trimmed;
    } else if (code == 90 && entity == "LWPOLYLINE") {
      const long long count = std::strtoll(trimmed.c_str(), nullptr, 10);
      if (count < 0 || count > point_limit)
        throw Error(label + ":" + std::to_string(line) + ": LWPOLYLINE declares " + trimmed +
                    " vertices, more than the file can hold");
    } else if (entity == "SPLINE" && (code == 72 || code == 73 || code == 74)) {
      const long long count = std::strtoll(trimmed.c_str(), nullptr, 10);
      const char* what = code == 72 ? " knots" : code == 73 ? " control points" : " fit points";
      if (count < 0 || count > (code == 72 ? knot_limit : point_limit))
        throw Error(label + ":" + std::to_string(line) + ": SPLINE declares " + trimmed + what +
                    ", more than the file can hold");
    }
  }
}

}  // namespace

DxfDrawing collect_drawing(const std::string& label, std::string_view bytes) {
  Collector collector(label);
  // dxflib's FILE* reader (unlike its istream one) reports the raw pairs we
  // need; fmemopen gives it the bytes without a temporary file. A binary
  // drawing becomes the same pairs in ASCII first (binary_dxf.h).
  std::string text = is_binary_dxf(bytes) ? ascii_from_binary_dxf(label, bytes) : std::string(bytes);
  if (text.empty()) throw Error(label + ": empty file");
  refuse_impossible_counts(label, text);
  FILE* file = fmemopen(text.data(), text.size(), "r");
  if (!file) throw Error(label + ": cannot be read as DXF");
  DL_Dxf dxf;
  while (dxf.readDxfGroups(file, &collector)) {
  }
  std::fclose(file);
  collector.finish();
  if (!collector.saw_section) throw Error(label + ": not a DXF drawing (no SECTION record)");
  return std::move(collector.drawing);
}

}  // namespace adit::dxf
