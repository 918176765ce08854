// A render engine that draws nothing and records every call, for tests: it
// keeps the uploaded meshes' sizes and bounds and each frame's draw list,
// and throws adit::Error on bad calls instead of showing them.
#pragma once

#include "render/render_engine.h"

#include <map>
#include <optional>

namespace adit::render {

class MockEngine final : public RenderEngine {
 public:
  enum class MeshKind { Triangles, Lines, Glyphs, Spheres };
  struct MeshRecord {
    MeshKind kind;
    std::size_t vertices = 0, primitives = 0, instances = 0;
    bool has_scalars = false, has_normals = false;
    Bounds bounds;
  };
  enum class CallKind { Mesh, ColourBar, AxisTriad };
  struct Call {
    CallKind kind;
    MeshId mesh;       // Mesh
    DrawStyle style;   // Mesh
    ColourBar bar;     // ColourBar
    TriadLabels triad; // AxisTriad
  };

  std::string backend_name() const override { return "mock"; }
  MeshId upload_triangles(const RenderMesh& mesh) override;
  MeshId upload_lines(const RenderMesh& mesh) override;
  MeshId upload_glyphs(const GlyphSet& glyphs) override;
  MeshId upload_spheres(const SphereSet& spheres) override;
  void release(MeshId mesh) override;
  Bounds bounds(MeshId mesh) const override;
  void begin_frame(const FrameSettings& frame) override;
  void draw(MeshId mesh, const DrawStyle& style) override;
  void draw_colour_bar(const ColourBar& bar) override;
  void draw_axis_triad(const TriadLabels& labels) override;
  void end_frame() override;
  Image read_pixels() override;

  const std::map<std::uint32_t, MeshRecord>& meshes() const { return meshes_; }
  // The draw list of the last finished frame, in the order it was drawn:
  // opaque meshes, transparent meshes far to near (which the OpenGL backend
  // composites order-independently, in one transparent pass), then overlays.
  const std::vector<Call>& last_frame() const { return finished_; }
  const FrameSettings& last_settings() const { return settings_; }
  int frames_finished() const { return frames_; }

 protected:
  void fail(const std::string& message) override;

 private:
  MeshId add(MeshRecord record);
  const MeshRecord& record(MeshId mesh) const;

  std::map<std::uint32_t, MeshRecord> meshes_;
  std::uint32_t next_id_ = 1;
  bool in_frame_ = false;
  FrameSettings settings_;
  std::vector<Call> pending_, finished_;
  int frames_ = 0;
};

}  // namespace adit::render
