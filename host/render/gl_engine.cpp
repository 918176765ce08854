// [SECTION] GPU meshes and upload
// [SECTION] Frame: background, opaque meshes, transparent layers, axis triad, overlay
// [SECTION] Impostor spheres
#include "render/gl_engine.h"

#include "render/confidence_legend.h"
#include "render/draw_order.h"
#include "render/font.h"
#include "render/gl_frame_targets.h"
#include "render/gl_shaders.h"
#include "render/sphere_occlusion.h"
#include "render/render_geometry_checks.h"
#include "render/overlay.h"
#include "render/shapes.h"

#include <adit/error.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include "render/gl_texture.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace adit::render {

// [SECTION] GPU meshes and upload

namespace {

enum class MeshKind { Triangles, Lines, Glyphs, Spheres };

struct GpuMesh {
  MeshKind kind = MeshKind::Triangles;
  GLuint vao = 0;
  // Spheres: centre, radius and scalar of each (5 floats, as uploaded),
  // a VAO reading the frame's large ones per instance (quads) and one
  // reading the frame's unhidden ones per vertex (render/sphere_occlusion.h).
  std::vector<float> spheres;
  GLuint instanced_vao = 0, shown_vao = 0;
  std::vector<GLuint> buffers;
  GLsizei index_count = 0, instance_count = 0;
  bool has_normals = false, has_scalars = false;
  Bounds bounds;
};

GLuint make_buffer(GLenum target, const void* data, std::size_t bytes) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  return buffer;
}

void float_attribute(GLuint location, int components, GLsizei stride = 0, std::size_t offset = 0) {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
}

std::vector<float> to_floats(const std::vector<Vec3>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (Vec3 p : v) out.insert(out.end(), {float(p.x), float(p.y), float(p.z)});
  return out;
}

// Uploads positions (already in scene coordinates), optional normals and
// scalars and the index buffer into a new VAO (left bound).
GpuMesh upload_arrays(MeshKind kind, const std::vector<float>& positions, const RenderMesh& mesh) {
  GpuMesh gpu;
  gpu.kind = kind;
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, positions.data(), positions.size() * sizeof(float)));
  float_attribute(0, 3);
  if (!mesh.normals.empty()) {
    const std::vector<float> normals = to_floats(mesh.normals);
    gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, normals.data(), normals.size() * sizeof(float)));
    float_attribute(1, 3);
    gpu.has_normals = true;
  }
  if (!mesh.scalars.empty()) {
    gpu.buffers.push_back(
        make_buffer(GL_ARRAY_BUFFER, mesh.scalars.data(), mesh.scalars.size() * sizeof(float)));
    float_attribute(2, 1);
    gpu.has_scalars = true;
  }
  gpu.buffers.push_back(make_buffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(),
                                    mesh.indices.size() * sizeof(std::uint32_t)));
  gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
  return gpu;
}

void destroy(GpuMesh& gpu) {
  glDeleteVertexArrays(1, &gpu.vao);
  if (gpu.instanced_vao) glDeleteVertexArrays(1, &gpu.instanced_vao);
  if (gpu.shown_vao) glDeleteVertexArrays(1, &gpu.shown_vao);
  glDeleteBuffers(static_cast<GLsizei>(gpu.buffers.size()), gpu.buffers.data());
  gpu = GpuMesh{};
}

GLuint make_texture_rgba(int width, int height, const void* pixels, GLenum filter) {
  return gl::make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height, filter, pixels);
}

// The pixel rectangle (x, y, width, height; GL window coordinates) that
// holds the bounds' projection, a pixel of margin around it; the whole
// picture when a corner lies behind the eye.
std::array<GLint, 4> screen_rectangle(const Bounds& b, const glm::mat4& view_projection, int width, int height) {
  const std::array<GLint, 4> all{0, 0, width, height};
  if (b.empty()) return {0, 0, 0, 0};
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec4 p = view_projection * glm::vec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                                                    c & 4 ? b.max.z : b.min.z, 1.0f);
    if (!(p.w > 1e-6f)) return all;
    const float x = (p.x / p.w * 0.5f + 0.5f) * width, y = (p.y / p.w * 0.5f + 0.5f) * height;
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  const GLint left = std::clamp(GLint(std::floor(x0)) - 1, 0, width), bottom = std::clamp(GLint(std::floor(y0)) - 1, 0, height);
  const GLint right = std::clamp(GLint(std::ceil(x1)) + 1, 0, width), top = std::clamp(GLint(std::ceil(y1)) + 1, 0, height);
  return {left, bottom, right - left, top - bottom};
}

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error";
  }
}

}  // namespace

namespace {

// The switches the mesh program is compiled with (see gl_shaders.cpp).
enum MeshVariant : unsigned {
  kUseScalars = 1u << 0,
  kBands = 1u << 1,
  kLit = 1u << 2,
  kHasNormals = 1u << 3,
  kOit = 1u << 4,
  kInstanced = 1u << 5,
  kAllVariants = (1u << 6) - 1,
};

std::string variant_defines(unsigned variant) {
  static const char* const names[] = {"USE_SCALARS", "BANDS", "LIT", "HAS_NORMALS", "OIT", "INSTANCED"};
  std::string defines;
  for (unsigned bit = 0; bit < 6; ++bit)
    if (variant & (1u << bit)) defines += std::string("#define ") + names[bit] + "\n";
  return defines;
}

// The three ways a sphere is drawn, by its radius on the screen (pixels):
// a plain point below kLodRadius, a point sprite up to the sprite limit,
// a quad beyond (see kSphereVertex).
enum class SpherePass : unsigned { Lod = 0, Sprite = 1, Quad = 2 };
constexpr float kLodRadius = 2.0f;
// Sprites vanish whole once their centre leaves the picture: beyond this,
// quads.
constexpr float kSpriteRadiusLimit = 16.0f;

std::string sphere_pass_define(SpherePass pass) {
  switch (pass) {
    case SpherePass::Lod: return "#define SPHERE_LOD\n";
    case SpherePass::Sprite: return "#define SPHERE_SPRITE\n";
    case SpherePass::Quad: return "#define SPHERE_QUAD\n";
  }
  return "";
}

}  // namespace

struct GlEngine::Impl {
  GLuint background_program = 0, overlay_program = 0, composite_program = 0;
  // Mesh programs by variant, compiled when first drawn with; sphere
  // programs by variant and pass (pass << 8 | variant).
  std::map<unsigned, GLuint> mesh_programs, sphere_programs;
  float sprite_radius_limit = kSpriteRadiusLimit;
  // Leave out plain-point spheres hidden behind others (a software
  // renderer's cost is per point); and its working buffers.
  bool sphere_occlusion = false;
  SphereOcclusion occlusion;
  std::vector<float> shown_spheres, large_spheres;
  std::size_t hidden_spheres = 0;  // left out in the last frame
  glm::mat4 projection{1.0f};  // of the frame being drawn
  // The transparent pass's weight depth range (u_depth_near, u_depth_far).
  float oit_depth_near = 0.0f, oit_depth_far = 1.0f;
  GLuint empty_vao = 0, overlay_vao = 0, overlay_vbo = 0;
  std::map<ColourMapId, GLuint> colour_maps;
  Font font{15.0f};
  GLuint font_texture = 0;
  GpuMesh arrow;

  std::map<std::uint32_t, GpuMesh> meshes;
  std::uint32_t next_id = 1;

  // Samples per pixel of the next frame.
  int samples = 4;
  GlFrameTargets targets;

  bool in_frame = false, have_frame = false;
  FrameSettings frame;
  std::vector<std::pair<MeshId, DrawStyle>> queue;
  std::vector<ColourBar> bars;
  std::optional<TriadLabels> triad;
  std::vector<std::string> errors;

  GLint uniform(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }
  GLuint mesh_program(unsigned variant);
  GLuint sphere_program(unsigned variant, SpherePass pass);
  void set_look(GLuint program, const DrawStyle& style, glm::vec3 colour, float opacity);
  void draw_spheres(GpuMesh& mesh, const DrawStyle& style, const glm::mat4& view);
  void draw_background();
  void draw_mesh(GpuMesh& mesh, const DrawStyle& style, const glm::mat4& view,
                 const glm::mat4& view_projection, const glm::mat4& model = glm::mat4(1.0f));
  void draw_transparent(const std::vector<std::size_t>& items, const glm::mat4& view,
                        const glm::mat4& view_projection);
  void draw_triad(const TriadLabels& labels, Overlay& overlay);
  void draw_overlay(const Overlay& overlay);
};

GlEngine::GlEngine() : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // Every switch on: the one source's whole text compiles (the others are
  // subsets of it and are compiled when first drawn with).
  m.mesh_program(kAllVariants);
  m.background_program = gl::build_program(gl::kBackgroundVertex, gl::kBackgroundFragment, "background");
  m.overlay_program = gl::build_program(gl::kOverlayVertex, gl::kOverlayFragment, "overlay");
  m.composite_program = gl::build_program(gl::kBackgroundVertex, gl::kCompositeFragment, "transparency composite");
  glGenVertexArrays(1, &m.empty_vao);

  for (ColourMapId id : all_colour_maps()) {
    std::vector<std::uint8_t> texels;
    for (glm::vec3 c : colour_map(id).sample(256))
      for (float channel : {c.r, c.g, c.b, 1.0f})
        texels.push_back(static_cast<std::uint8_t>(std::clamp(channel, 0.0f, 1.0f) * 255.0f + 0.5f));
    m.colour_maps[id] = make_texture_rgba(256, 1, texels.data(), GL_LINEAR);
  }
  m.font_texture = make_texture_rgba(m.font.atlas_width(), m.font.atlas_height(),
                                     m.font.atlas_pixels().data(), GL_LINEAR);

  glGenVertexArrays(1, &m.overlay_vao);
  glBindVertexArray(m.overlay_vao);
  glGenBuffers(1, &m.overlay_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
  float_attribute(0, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, position));
  float_attribute(1, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, uv));
  float_attribute(2, 4, sizeof(OverlayVertex), offsetof(OverlayVertex, colour));

  const RenderMesh arrow = arrow_mesh();
  m.arrow = upload_arrays(MeshKind::Triangles, to_floats(arrow.positions), arrow);
  glBindVertexArray(0);

  GLint max_samples = 4;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  m.samples = std::clamp(max_samples, 1, 4);
  // A sprite is 2 r + 3 pixels across; beyond the driver's largest point, quads.
  GLfloat point_sizes[2] = {1.0f, 64.0f};
  glGetFloatv(GL_POINT_SIZE_RANGE, point_sizes);
  m.sprite_radius_limit = std::clamp(0.5f * (point_sizes[1] - 3.0f), kLodRadius, kSpriteRadiusLimit);
  m.sphere_program(kUseScalars | kBands | kLit | kOit, SpherePass::Sprite);
  m.sphere_occlusion = software_renderer();
}

GlEngine::~GlEngine() {
  Impl& m = *impl_;
  for (auto& entry : m.meshes) destroy(entry.second);
  destroy(m.arrow);
  m.targets.release();
  for (auto& entry : m.colour_maps) glDeleteTextures(1, &entry.second);
  glDeleteTextures(1, &m.font_texture);
  glDeleteBuffers(1, &m.overlay_vbo);
  glDeleteVertexArrays(1, &m.overlay_vao);
  glDeleteVertexArrays(1, &m.empty_vao);
  for (auto& entry : m.mesh_programs) glDeleteProgram(entry.second);
  for (auto& entry : m.sphere_programs) glDeleteProgram(entry.second);
  glDeleteProgram(m.background_program);
  glDeleteProgram(m.overlay_program);
  glDeleteProgram(m.composite_program);
}

void GlEngine::fail(const std::string& message) { impl_->errors.push_back("render engine: " + message); }

std::vector<std::string> GlEngine::take_errors() {
  std::vector<std::string> errors;
  errors.swap(impl_->errors);
  return errors;
}

std::string GlEngine::driver_description() {
  const GLubyte* renderer = glGetString(GL_RENDERER);
  const GLubyte* version = glGetString(GL_VERSION);
  return std::string(renderer ? reinterpret_cast<const char*>(renderer) : "?") + " / " +
         (version ? reinterpret_cast<const char*>(version) : "?");
}

bool GlEngine::software_renderer() {
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (!renderer) return false;
  const std::string name(reinterpret_cast<const char*>(renderer));
  for (const char* software : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (name.find(software) != std::string::npos) return true;
  return false;
}

MeshId GlEngine::upload_triangles(const RenderMesh& mesh) {
  if (std::string problem = check_mesh(mesh, 3, "triangle mesh"); !problem.empty()) {
    fail(problem);
    return {};
  }
  std::vector<float> positions;
  positions.reserve(mesh.positions.size() * 3);
  for (Vec3 p : mesh.positions) {
    const glm::vec3 s = to_scene(p);
    positions.insert(positions.end(), {s.x, s.y, s.z});
  }
  GpuMesh gpu = upload_arrays(MeshKind::Triangles, positions, mesh);
  gpu.bounds = mesh_bounds(mesh, [this](Vec3 p) { return to_scene(p); });
  glBindVertexArray(0);
  const MeshId id{impl_->next_id++};
  impl_->meshes[id.value] = std::move(gpu);
  return id;
}

MeshId GlEngine::upload_lines(const RenderMesh& mesh) {
  if (std::string problem = check_mesh(mesh, 2, "line set"); !problem.empty()) {
    fail(problem);
    return {};
  }
  RenderMesh without_normals = mesh;
  without_normals.normals.clear();
  std::vector<float> positions;
  for (Vec3 p : mesh.positions) {
    const glm::vec3 s = to_scene(p);
    positions.insert(positions.end(), {s.x, s.y, s.z});
  }
  GpuMesh gpu = upload_arrays(MeshKind::Lines, positions, without_normals);
  gpu.bounds = mesh_bounds(mesh, [this](Vec3 p) { return to_scene(p); });
  glBindVertexArray(0);
  const MeshId id{impl_->next_id++};
  impl_->meshes[id.value] = std::move(gpu);
  return id;
}

MeshId GlEngine::upload_glyphs(const GlyphSet& glyphs) {
  if (std::string problem = check_glyphs(glyphs); !problem.empty()) {
    fail(problem);
    return {};
  }
  RenderMesh shape = glyphs.shape;
  shape.scalars.clear();  // glyph colour comes from the instance
  GpuMesh gpu = upload_arrays(MeshKind::Glyphs, to_floats(shape.positions), shape);
  // Per instance: origin, three axes, scalar (13 floats).
  std::vector<float> instances;
  instances.reserve(glyphs.instances.size() * 13);
  for (const GlyphInstance& g : glyphs.instances) {
    const glm::vec3 o = to_scene(g.origin);
    instances.insert(instances.end(), {o.x, o.y, o.z});
    for (Vec3 a : g.axes) instances.insert(instances.end(), {float(a.x), float(a.y), float(a.z)});
    instances.push_back(g.scalar);
  }
  gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, instances.data(), instances.size() * sizeof(float)));
  const GLsizei stride = 13 * sizeof(float);
  for (GLuint a = 0; a < 5; ++a) {
    float_attribute(3 + a, a < 4 ? 3 : 1, stride, a * 3 * sizeof(float));
    glVertexAttribDivisor(3 + a, 1);
  }
  glBindVertexArray(0);
  gpu.instance_count = static_cast<GLsizei>(glyphs.instances.size());
  gpu.has_scalars = true;
  gpu.bounds = glyph_bounds(glyphs, [this](Vec3 p) { return to_scene(p); });
  const MeshId id{impl_->next_id++};
  impl_->meshes[id.value] = std::move(gpu);
  return id;
}

MeshId GlEngine::upload_spheres(const SphereSet& spheres) {
  if (std::string problem = check_spheres(spheres); !problem.empty()) {
    fail(problem);
    return {};
  }
  // Per sphere: centre (scene coordinates), radius, scalar (5 floats).
  const std::size_t n = spheres.centres.size();
  GpuMesh gpu;
  gpu.kind = MeshKind::Spheres;
  gpu.spheres.reserve(n * 5);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 c = to_scene(spheres.centres[i]);
    gpu.spheres.insert(gpu.spheres.end(),
                       {c.x, c.y, c.z, spheres.radii[i], spheres.scalars.empty() ? 0.0f : spheres.scalars[i]});
  }
  // Points read every sphere per vertex (or, on a software renderer, the
  // frame's unhidden ones from a buffer of their own); quads the frame's
  // large ones per instance, from another.
  gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, gpu.spheres.data(), gpu.spheres.size() * sizeof(float)));
  gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, nullptr, 0));
  gpu.buffers.push_back(make_buffer(GL_ARRAY_BUFFER, nullptr, 0));
  const GLsizei stride = 5 * sizeof(float);
  for (GLuint* vao : {&gpu.vao, &gpu.instanced_vao, &gpu.shown_vao}) {
    glGenVertexArrays(1, vao);
    glBindVertexArray(*vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.buffers[vao == &gpu.vao ? 0 : vao == &gpu.instanced_vao ? 1 : 2]);
    float_attribute(0, 4, stride, 0);
    float_attribute(1, 1, stride, 4 * sizeof(float));
    if (vao == &gpu.instanced_vao) {
      glVertexAttribDivisor(0, 1);
      glVertexAttribDivisor(1, 1);
    }
  }
  glBindVertexArray(0);
  gpu.instance_count = static_cast<GLsizei>(n);
  gpu.has_scalars = !spheres.scalars.empty();
  gpu.bounds = sphere_bounds(spheres, [this](Vec3 p) { return to_scene(p); });
  const MeshId id{impl_->next_id++};
  impl_->meshes[id.value] = std::move(gpu);
  return id;
}

void GlEngine::release(MeshId mesh) {
  auto it = impl_->meshes.find(mesh.value);
  if (it == impl_->meshes.end()) return fail("release of unknown mesh " + std::to_string(mesh.value));
  destroy(it->second);
  impl_->meshes.erase(it);
}

Bounds GlEngine::bounds(MeshId mesh) const {
  auto it = impl_->meshes.find(mesh.value);
  return it == impl_->meshes.end() ? Bounds{} : it->second.bounds;
}

unsigned int GlEngine::colour_texture() const { return impl_->targets.picture_texture(); }

// [SECTION] Frame: background, meshes, axis triad, overlay

void GlEngine::begin_frame(const FrameSettings& frame) {
  Impl& m = *impl_;
  if (m.in_frame) fail("begin_frame called twice without end_frame");
  if (frame.width <= 0 || frame.height <= 0 || frame.width > 16384 || frame.height > 16384)
    throw Error("render engine: picture size " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " is out of range");
  m.targets.prepare(frame.width, frame.height, m.samples);
  m.frame = frame;
  m.in_frame = true;
  m.hidden_spheres = 0;
  m.queue.clear();
  m.bars.clear();
  m.triad.reset();
}

void GlEngine::draw(MeshId mesh, const DrawStyle& style) {
  if (!impl_->in_frame) return fail("draw outside a frame");
  if (!impl_->meshes.count(mesh.value)) return fail("draw of unknown mesh " + std::to_string(mesh.value));
  impl_->queue.emplace_back(mesh, style);
}

void GlEngine::draw_colour_bar(const ColourBar& bar) {
  if (!impl_->in_frame) return fail("colour bar outside a frame");
  if (!(bar.mapping.max > bar.mapping.min)) return fail("colour bar range is empty");
  impl_->bars.push_back(bar);
}

void GlEngine::draw_axis_triad(const TriadLabels& labels) {
  if (!impl_->in_frame) return fail("axis triad outside a frame");
  impl_->triad = labels;
}

// Drawn after the opaque meshes, on the far plane and tested against their
// depth (LEQUAL passes the cleared 1.0): only the samples no mesh covers
// are shaded, which a software renderer gains from.
void GlEngine::Impl::draw_background() {
  glDepthMask(GL_FALSE);
  glUseProgram(background_program);
  glUniform3fv(uniform(background_program, "u_top"), 1, glm::value_ptr(frame.background_top));
  glUniform3fv(uniform(background_program, "u_bottom"), 1, glm::value_ptr(frame.background_bottom));
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

GLuint GlEngine::Impl::mesh_program(unsigned variant) {
  auto found = mesh_programs.find(variant);
  if (found != mesh_programs.end()) return found->second;
  const GLuint program =
      gl::build_program(gl::kMeshVertex, gl::kMeshFragment, "mesh", variant_defines(variant),
                        std::string(gl::kShadingLibrary) + gl::kOutputLibrary);
  mesh_programs[variant] = program;
  return program;
}

void GlEngine::Impl::set_look(GLuint p, const DrawStyle& style, glm::vec3 colour, float opacity) {
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_maps.at(style.scalars.map));
  glUniform1i(uniform(p, "u_colour_map"), 0);
  glUniform3fv(uniform(p, "u_colour"), 1, glm::value_ptr(colour));
  glUniform1f(uniform(p, "u_min"), style.scalars.min);
  glUniform1f(uniform(p, "u_max"), style.scalars.max);
  glUniform1i(uniform(p, "u_bands"), std::max(style.scalars.bands, 0));
  glUniform1f(uniform(p, "u_opacity"), opacity);
  glUniform1f(uniform(p, "u_depth_near"), oit_depth_near);
  glUniform1f(uniform(p, "u_depth_far"), oit_depth_far);
}

void GlEngine::Impl::draw_mesh(GpuMesh& mesh, const DrawStyle& style, const glm::mat4& view,
                               const glm::mat4& view_projection, const glm::mat4& model) {
  const bool scalars = style.use_scalars && mesh.has_scalars && style.scalars.max > style.scalars.min;
  const float opacity = std::clamp(style.opacity, 0.0f, 1.0f);
  // Selects and sets up the program for one look; false (and an error for
  // the log) when it does not compile.
  auto use_look = [&](bool use_scalars, glm::vec3 colour, bool lit, float look_opacity) {
    unsigned variant = 0;
    if (use_scalars) variant |= kUseScalars | (style.scalars.bands > 0 ? kBands : 0u);
    if (lit) variant |= kLit | (mesh.has_normals ? kHasNormals : 0u);
    if (opacity < 1.0f) variant |= kOit;
    if (mesh.kind == MeshKind::Glyphs) variant |= kInstanced;
    GLuint p = 0;
    try {
      p = mesh_program(variant);
    } catch (const Error& e) {
      errors.push_back(e.what());
      return false;
    }
    glUseProgram(p);
    glUniformMatrix4fv(uniform(p, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(uniform(p, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniformMatrix4fv(uniform(p, "u_model"), 1, GL_FALSE, glm::value_ptr(model));
    set_look(p, style, colour, look_opacity);
    return true;
  };
  if (mesh.kind == MeshKind::Spheres) return draw_spheres(mesh, style, view);
  if (!use_look(scalars, style.colour, style.lit && mesh.kind != MeshKind::Lines, opacity)) return;
  glBindVertexArray(mesh.vao);
  // Attributes a mesh lacks read these constants.
  if (!mesh.has_normals) glVertexAttrib3f(1, 0.0f, 0.0f, 0.0f);
  if (!mesh.has_scalars) glVertexAttrib1f(2, 0.0f);

  auto submit = [&](GLenum mode) {
    if (mesh.kind == MeshKind::Glyphs)
      glDrawElementsInstanced(mode, mesh.index_count, GL_UNSIGNED_INT, nullptr, mesh.instance_count);
    else
      glDrawElements(mode, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  };
  if (mesh.kind == MeshKind::Lines) {
    glLineWidth(style.line_width);
    submit(GL_LINES);
    return;
  }
  if (opacity < 1.0f) {
    // In the transparent pass (draw_transparent): every face once, in any
    // order, without writing depth.
    submit(GL_TRIANGLES);
  } else {
    glEnable(GL_POLYGON_OFFSET_FILL);  // keeps wireframe edges on top
    glPolygonOffset(1.0f, 1.0f);
    submit(GL_TRIANGLES);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  if (style.wireframe && use_look(false, style.wire_colour, false, std::min(1.0f, opacity + 0.3f))) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(style.line_width);
    submit(GL_TRIANGLES);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
}

void GlEngine::Impl::draw_transparent(const std::vector<std::size_t>& items, const glm::mat4& view,
                                      const glm::mat4& view_projection) {
  // Accumulate every transparent layer against (a copy of) the opaque
  // depth, order free: sums and products commute. Accumulating and
  // compositing stay inside the layers' screen rectangle; the clears are
  // whole (a software renderer clears whole targets fastest).
  Bounds covered;
  for (std::size_t i : items) covered.add(meshes.at(queue[i].first.value).bounds);
  const std::array<GLint, 4> box = screen_rectangle(covered, view_projection, frame.width, frame.height);
  if (box[2] <= 0 || box[3] <= 0) return;
  targets.share_depth(box);
  glBindFramebuffer(GL_FRAMEBUFFER, targets.transparent_framebuffer());
  const GLfloat no_colour[] = {0, 0, 0, 1}, no_weight[] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, no_colour);
  glClearBufferfv(GL_COLOR, 1, no_weight);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box[0], box[1], box[2], box[3]);
  glDepthMask(GL_FALSE);
  // rgb: sums (both targets); alpha: revealage *= (1 - alpha).
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  // The weight's depth range: the scene's bounding sphere, as the
  // projection's near and far planes.
  const Camera& camera = frame.camera;
  float near_depth = 0.0f, far_depth = 1.0f;
  if (!frame.scene_bounds.empty()) {
    const float depth = glm::dot(frame.scene_bounds.centre() - camera.eye(), camera.forward());
    const float radius = frame.scene_bounds.radius() * 1.01f + 1e-6f;
    near_depth = std::max(depth - radius, 0.0f);
    far_depth = std::max(depth + radius, near_depth + 1e-6f);
  }
  oit_depth_near = near_depth;
  oit_depth_far = far_depth;
  for (std::size_t i : items) draw_mesh(meshes.at(queue[i].first.value), queue[i].second, view, view_projection);
  glDepthMask(GL_TRUE);

  glBindFramebuffer(GL_FRAMEBUFFER, targets.draw_framebuffer());
  glDisable(GL_DEPTH_TEST);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(composite_program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, targets.accumulation_texture());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, targets.weight_texture());
  glUniform1i(uniform(composite_program, "u_accumulation"), 0);
  glUniform1i(uniform(composite_program, "u_weight"), 1);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
}

void GlEngine::Impl::draw_triad(const TriadLabels& labels, Overlay& overlay) {
  const int size = std::clamp(std::min(frame.width, frame.height) / 4, 90, 150);
  const int x0 = 8, y0 = 8;  // bottom-left corner, GL window coordinates
  glViewport(x0, y0, size, size);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, size, size);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);

  const Camera& camera = frame.camera;
  const glm::mat4 view = glm::lookAt(-3.0f * camera.forward(), glm::vec3(0.0f), camera.up());
  const glm::mat4 projection = glm::ortho(-1.45f, 1.45f, -1.45f, 1.45f, 0.1f, 10.0f);
  const AxisFrame& axes = camera.axes();
  struct Arrow {
    glm::vec3 direction, colour;
    const std::string* label;
  };
  const Arrow arrows[] = {{axes.east, {0.86f, 0.30f, 0.26f}, &labels.east},
                          {axes.north, {0.36f, 0.74f, 0.34f}, &labels.north},
                          {axes.up, {0.30f, 0.50f, 0.92f}, &labels.up}};
  for (const Arrow& a : arrows) {
    // Rotate +z onto the direction; any perpendicular pair completes the frame.
    const glm::vec3 z = glm::normalize(a.direction);
    const glm::vec3 helper = std::fabs(z.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, z));
    const glm::vec3 y = glm::cross(z, x);
    const glm::mat4 model(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1));
    DrawStyle style;
    style.use_scalars = false;
    style.colour = a.colour;
    draw_mesh(arrow, style, view, projection * view, model);

    const glm::vec4 clip = projection * view * glm::vec4(z * 1.22f, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const glm::vec2 pixel(x0 + (ndc.x * 0.5f + 0.5f) * size,
                          float(frame.height) - (y0 + (ndc.y * 0.5f + 0.5f) * size));
    overlay.outlined_text(pixel - glm::vec2(0, 0.5f * overlay.font().line_height()), *a.label,
                          glm::vec4(0.96f, 0.96f, 0.97f, 1.0f), Align::Centre);
  }
  glViewport(0, 0, frame.width, frame.height);
}

void GlEngine::Impl::draw_overlay(const Overlay& overlay) {
  if (overlay.vertices().empty()) return;
  glDisable(GL_DEPTH_TEST);
  glUseProgram(overlay_program);
  glUniform2f(uniform(overlay_program, "u_screen"), float(frame.width), float(frame.height));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, font_texture);
  glUniform1i(uniform(overlay_program, "u_atlas"), 0);
  glBindVertexArray(overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(overlay.vertices().size() * sizeof(OverlayVertex)),
               overlay.vertices().data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(overlay.vertices().size()));
}

void GlEngine::end_frame() {
  Impl& m = *impl_;
  if (!m.in_frame) return fail("end_frame without begin_frame");
  m.in_frame = false;

  glBindFramebuffer(GL_FRAMEBUFFER, m.targets.draw_framebuffer());
  glViewport(0, 0, m.frame.width, m.frame.height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  // The background and opaque meshes replace what is there: without
  // blending a software renderer need not read the framebuffer back.
  glDisable(GL_BLEND);
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  const float aspect = float(m.frame.width) / float(m.frame.height);
  const glm::mat4 view = m.frame.camera.view_matrix();
  m.projection = m.frame.camera.projection_matrix(aspect, m.frame.scene_bounds);
  const glm::mat4 view_projection = m.projection * view;
  std::vector<DrawItem> items;
  for (const auto& [id, style] : m.queue) items.push_back({m.meshes.at(id.value).bounds, style.opacity});
  std::vector<std::size_t> transparent;
  for (std::size_t i : draw_order(items, m.frame.camera)) {
    if (m.queue[i].second.opacity < 1.0f) transparent.push_back(i);
    else m.draw_mesh(m.meshes.at(m.queue[i].first.value), m.queue[i].second, view, view_projection);
  }
  m.draw_background();
  // From here on colour blends over what is there; alpha stays opaque.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!transparent.empty()) m.draw_transparent(transparent, view, view_projection);

  Overlay overlay(m.font);
  if (m.triad) m.draw_triad(*m.triad, overlay);
  float bars_right = 0;
  for (const ColourBar& bar : m.bars)
    bars_right = bar.hue_confidence ? add_confidence_legend(overlay, bar, m.frame.width, m.frame.height, bars_right)
                                    : add_colour_bar(overlay, bar, m.frame.width, m.frame.height, bars_right);
  add_title(overlay, m.frame.title, m.frame.width);
  if (m.frame.scale_bar && m.frame.camera.orthographic())
    add_scale_bar(overlay, 2.0 * m.frame.camera.half_height() / m.frame.height, m.frame.width, m.frame.height);
  m.draw_overlay(overlay);

  m.targets.resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    m.errors.push_back(std::string("render engine: ") + gl_error_name(e) + " while drawing");
  m.have_frame = true;
}

void GlEngine::set_samples(int samples) {
  Impl& m = *impl_;
  GLint max_samples = 4;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int wanted = std::clamp(samples, 1, std::max(1, int(max_samples)));
  m.samples = wanted;
}

int GlEngine::samples() const { return impl_->samples; }

void GlEngine::set_sphere_occlusion(bool on) { impl_->sphere_occlusion = on; }
bool GlEngine::sphere_occlusion() const { return impl_->sphere_occlusion; }
std::size_t GlEngine::hidden_spheres() const { return impl_->hidden_spheres; }

void GlEngine::finish() { glFinish(); }

Image GlEngine::read_pixels() {
  Impl& m = *impl_;
  if (!m.have_frame) throw Error("render engine: read_pixels before any frame");
  Image image;
  image.width = m.targets.width();
  image.height = m.targets.height();
  image.rgba.resize(std::size_t(image.width) * image.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.targets.picture_framebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  flip_rows(image);
  return image;
}

// [SECTION] Impostor spheres

GLuint GlEngine::Impl::sphere_program(unsigned variant, SpherePass pass) {
  const unsigned key = unsigned(pass) << 8 | variant;
  auto found = sphere_programs.find(key);
  if (found != sphere_programs.end()) return found->second;
  const GLuint program =
      gl::build_program(gl::kSphereVertex, gl::kSphereFragment, "sphere", variant_defines(variant) + sphere_pass_define(pass),
                        std::string(gl::kShadingLibrary) + gl::kOutputLibrary, gl::kShadingLibrary);
  sphere_programs[key] = program;
  return program;
}

void GlEngine::Impl::draw_spheres(GpuMesh& mesh, const DrawStyle& style, const glm::mat4& view) {
  if (mesh.instance_count == 0) return;
  const bool scalars = style.use_scalars && mesh.has_scalars && style.scalars.max > style.scalars.min;
  const float opacity = std::clamp(style.opacity, 0.0f, 1.0f);
  unsigned variant = style.lit ? kLit : 0u;
  if (scalars) variant |= kUseScalars | (style.scalars.bands > 0 ? kBands : 0u);
  if (opacity < 1.0f) variant |= kOit;
  const glm::vec2 viewport(float(frame.width), float(frame.height));
  // The large ones are picked here (an instanced draw of every sphere
  // would cost a software renderer far more than the few quads it draws)
  // and, on a software renderer, the plain points nearer ones hide are
  // left out (its cost is per point).
  SphereFrame selection;
  selection.view = view;
  selection.projection = projection;
  selection.viewport = viewport;
  selection.point_radius = kLodRadius;
  selection.large_radius = sprite_radius_limit;
  selection.occlude = sphere_occlusion && opacity >= 1.0f && targets.samples() == 1;
  hidden_spheres += occlusion.select(mesh.spheres, selection, shown_spheres, large_spheres);
  const std::vector<float>& large = large_spheres;
  const glm::mat4 inverse_projection = glm::inverse(projection);
  struct Pass {
    SpherePass kind;
    float min, max;
  };
  const Pass passes[] = {{SpherePass::Lod, 0.0f, kLodRadius},
                         {SpherePass::Sprite, kLodRadius, sprite_radius_limit},
                         {SpherePass::Quad, sprite_radius_limit, std::numeric_limits<float>::infinity()}};
  glEnable(GL_PROGRAM_POINT_SIZE);
  GLsizei points = mesh.instance_count;
  GLuint point_vao = mesh.vao;
  if (selection.occlude) {
    glBindBuffer(GL_ARRAY_BUFFER, mesh.buffers[2]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(shown_spheres.size() * sizeof(float)), shown_spheres.data(),
                 GL_STREAM_DRAW);
    points = GLsizei(shown_spheres.size() / 5);
    point_vao = mesh.shown_vao;
  }
  for (const Pass& pass : passes) {
    if (pass.kind == SpherePass::Quad && large.empty()) continue;
    GLuint p = 0;
    try {
      p = sphere_program(variant, pass.kind);
    } catch (const Error& e) {
      errors.push_back(e.what());
      break;
    }
    glUseProgram(p);
    glUniformMatrix4fv(uniform(p, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(uniform(p, "u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniformMatrix4fv(uniform(p, "u_inverse_projection"), 1, GL_FALSE, glm::value_ptr(inverse_projection));
    glUniform2f(uniform(p, "u_viewport"), viewport.x, viewport.y);
    glUniform1f(uniform(p, "u_pixel_min"), pass.min);
    glUniform1f(uniform(p, "u_pixel_max"), pass.max);
    set_look(p, style, style.colour, opacity);
    if (pass.kind == SpherePass::Quad) {
      glBindBuffer(GL_ARRAY_BUFFER, mesh.buffers[1]);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(large.size() * sizeof(float)), large.data(), GL_STREAM_DRAW);
      glBindVertexArray(mesh.instanced_vao);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(large.size() / 5));
    } else {
      glBindVertexArray(point_vao);
      glDrawArrays(GL_POINTS, 0, points);
    }
  }
  glDisable(GL_PROGRAM_POINT_SIZE);
}

}  // namespace adit::render
