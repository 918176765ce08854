#include "render/mock_engine.h"

#include "render/draw_order.h"
#include "render/render_geometry_checks.h"

#include <adit/error.h>

#include <cmath>

namespace adit::render {

void MockEngine::fail(const std::string& message) { throw Error("render engine: " + message); }

MeshId MockEngine::add(MeshRecord record) {
  const MeshId id{next_id_++};
  meshes_[id.value] = record;
  return id;
}

const MockEngine::MeshRecord& MockEngine::record(MeshId mesh) const {
  auto it = meshes_.find(mesh.value);
  if (it == meshes_.end())
    const_cast<MockEngine*>(this)->fail("no mesh " + std::to_string(mesh.value));
  return it->second;
}

MeshId MockEngine::upload_triangles(const RenderMesh& mesh) {
  if (std::string problem = check_mesh(mesh, 3, "triangle mesh"); !problem.empty()) fail(problem);
  auto scene = [this](Vec3 p) { return to_scene(p); };
  return add({MeshKind::Triangles, mesh.positions.size(), mesh.indices.size() / 3, 0,
              !mesh.scalars.empty(), !mesh.normals.empty(), mesh_bounds(mesh, scene)});
}

MeshId MockEngine::upload_lines(const RenderMesh& mesh) {
  if (std::string problem = check_mesh(mesh, 2, "line set"); !problem.empty()) fail(problem);
  auto scene = [this](Vec3 p) { return to_scene(p); };
  return add({MeshKind::Lines, mesh.positions.size(), mesh.indices.size() / 2, 0,
              !mesh.scalars.empty(), false, mesh_bounds(mesh, scene)});
}

MeshId MockEngine::upload_glyphs(const GlyphSet& glyphs) {
  if (std::string problem = check_glyphs(glyphs); !problem.empty()) fail(problem);
  auto scene = [this](Vec3 p) { return to_scene(p); };
  return add({MeshKind::Glyphs, glyphs.shape.positions.size(), glyphs.shape.indices.size() / 3,
              glyphs.instances.size(), true, !glyphs.shape.normals.empty(),
              glyph_bounds(glyphs, scene)});
}

MeshId MockEngine::upload_spheres(const SphereSet& spheres) {
  if (std::string problem = check_spheres(spheres); !problem.empty()) fail(problem);
  auto scene = [this](Vec3 p) { return to_scene(p); };
  return add({MeshKind::Spheres, 0, 0, spheres.centres.size(), !spheres.scalars.empty(), false,
              sphere_bounds(spheres, scene)});
}

void MockEngine::release(MeshId mesh) {
  record(mesh);
  meshes_.erase(mesh.value);
}

Bounds MockEngine::bounds(MeshId mesh) const { return record(mesh).bounds; }

void MockEngine::begin_frame(const FrameSettings& frame) {
  if (in_frame_) fail("begin_frame called twice without end_frame");
  if (frame.width <= 0 || frame.height <= 0)
    fail("frame size " + std::to_string(frame.width) + "x" + std::to_string(frame.height));
  in_frame_ = true;
  settings_ = frame;
  pending_.clear();
}

void MockEngine::draw(MeshId mesh, const DrawStyle& style) {
  if (!in_frame_) fail("draw outside a frame");
  record(mesh);
  if (!(style.opacity >= 0.0f && style.opacity <= 1.0f))
    fail("opacity " + std::to_string(style.opacity) + " is outside [0, 1]");
  if (style.use_scalars && !(style.scalars.max > style.scalars.min))
    fail("scalar range [" + std::to_string(style.scalars.min) + ", " +
         std::to_string(style.scalars.max) + "] is empty");
  if (style.scalars.bands < 0) fail("negative number of colour bands");
  Call call{CallKind::Mesh, mesh, style, {}, {}};
  pending_.push_back(call);
}

void MockEngine::draw_colour_bar(const ColourBar& bar) {
  if (!in_frame_) fail("colour bar outside a frame");
  if (!(bar.mapping.max > bar.mapping.min)) fail("colour bar range is empty");
  pending_.push_back({CallKind::ColourBar, {}, {}, bar, {}});
}

void MockEngine::draw_axis_triad(const TriadLabels& labels) {
  if (!in_frame_) fail("axis triad outside a frame");
  pending_.push_back({CallKind::AxisTriad, {}, {}, {}, labels});
}

void MockEngine::end_frame() {
  if (!in_frame_) fail("end_frame without begin_frame");
  std::vector<DrawItem> items;
  std::vector<Call> meshes, overlays;
  for (const Call& c : pending_) {
    if (c.kind == CallKind::Mesh) {
      meshes.push_back(c);
      items.push_back({record(c.mesh).bounds, c.style.opacity});
    } else {
      overlays.push_back(c);
    }
  }
  finished_.clear();
  for (std::size_t i : draw_order(items, settings_.camera)) finished_.push_back(meshes[i]);
  finished_.insert(finished_.end(), overlays.begin(), overlays.end());
  in_frame_ = false;
  ++frames_;
}

Image MockEngine::read_pixels() {
  if (frames_ == 0) fail("read_pixels before any frame");
  Image image;
  image.width = settings_.width;
  image.height = settings_.height;
  image.rgba.assign(std::size_t(image.width) * image.height * 4, 0);
  return image;
}

}  // namespace adit::render
