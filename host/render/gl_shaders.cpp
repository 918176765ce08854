#include "render/gl_shaders.h"

#include <adit/error.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <vector>

namespace adit::render::gl {

// Triangles, lines and instanced glyphs share one source, compiled per
// combination of the switches a draw needs (INSTANCED here; USE_SCALARS,
// BANDS, LIT, HAS_NORMALS, OIT in the fragment shader): a software
// renderer runs every branch of a uniform-driven shader. Glyph instances
// map the unit shape with the 3x3 frame `axes`; normals go through its
// cofactor matrix (det * inverse transpose), right for any non-degenerate
// frame, including non-uniform scale.
const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_scalar;
layout(location = 3) in vec3 i_origin;
layout(location = 4) in vec3 i_axis0;
layout(location = 5) in vec3 i_axis1;
layout(location = 6) in vec3 i_axis2;
layout(location = 7) in float i_scalar;
uniform mat4 u_view_projection;
uniform mat4 u_view;
uniform mat4 u_model;
out vec3 v_view_position;
out vec3 v_view_normal;
out float v_scalar;
void main() {
  vec3 p = a_position;
  vec3 n = a_normal;
  float s = a_scalar;
#ifdef INSTANCED
  p = i_origin + mat3(i_axis0, i_axis1, i_axis2) * a_position;
  n = mat3(cross(i_axis1, i_axis2), cross(i_axis2, i_axis0), cross(i_axis0, i_axis1)) * a_normal;
  s = i_scalar;
#endif
  vec4 world = u_model * vec4(p, 1.0);
  v_view_position = (u_view * world).xyz;
  v_view_normal = mat3(u_view) * mat3(u_model) * n;
  v_scalar = s;
  gl_Position = u_view_projection * world;
}
)";

// What mesh and sphere shaders share, inserted after the switches
// (USE_SCALARS, BANDS, LIT, OIT): the scalar's colour and two-sided
// Blinn-Phong with a key light above-left of the viewer, a weaker fill from
// the right and a sky/ground ambient, in view space so the lighting follows
// the camera (kShadingLibrary); the fragment's output, plain or weighted
// for the transparent pass (kOutputLibrary).
const char* const kShadingLibrary = R"(
uniform vec3 u_colour;
uniform sampler2D u_colour_map;
uniform float u_min;
uniform float u_max;
uniform int u_bands;
vec3 base_colour(float scalar) {
  vec3 base = u_colour;
#ifdef USE_SCALARS
  float t = clamp((scalar - u_min) / (u_max - u_min), 0.0, 1.0);
#ifdef BANDS
  t = (min(floor(t * float(u_bands)), float(u_bands - 1)) + 0.5) / float(u_bands);
#endif
  base = texture(u_colour_map, vec2(t * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
#endif
  return base;
}
// n: any length (zero: facing the viewer); view_position: the point shaded.
vec3 shade(vec3 base, vec3 n, vec3 view_position) {
#ifdef LIT
  n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
  vec3 v = normalize(-view_position);
  if (dot(n, v) < 0.0) n = -n;
  vec3 key = normalize(vec3(-0.3, 0.45, 0.85));
  vec3 fill = normalize(vec3(0.65, -0.2, 0.45));
  float diffuse = 0.56 * max(dot(n, key), 0.0) + 0.28 * max(dot(n, fill), 0.0);
  float ambient = 0.28 + 0.06 * n.y;
  float specular = 0.16 * pow(max(dot(n, normalize(key + v)), 0.0), 40.0);
  return base * (ambient + diffuse) + vec3(specular);
#else
  return base;
#endif
}
)";

const char* const kOutputLibrary = R"(
uniform float u_opacity;
uniform float u_depth_near;
uniform float u_depth_far;
layout(location = 0) out vec4 frag_colour;
#ifdef OIT
layout(location = 1) out vec4 frag_weight;
#endif
void write_colour(vec3 colour, vec3 view_position) {
#ifdef OIT
  // Weighted blended order-independent transparency (McGuire & Bavoil
  // 2013): target 0 sums premultiplied colour * w in rgb and multiplies
  // (1 - alpha) into a (the revealage); target 1 sums alpha * w. The
  // weight falls with depth across the scene's depth range (0 nearest,
  // 1 farthest) so nearer surfaces dominate, within half-float range.
  float d = clamp((-view_position.z - u_depth_near) / max(u_depth_far - u_depth_near, 1e-6), 0.0, 1.0);
  float w = u_opacity * max(1e-2, 3e3 * pow(1.0 - d, 3.0));
  frag_colour = vec4(colour * u_opacity * w, u_opacity);
  frag_weight = vec4(u_opacity * w);
#else
  frag_colour = vec4(colour, u_opacity);
#endif
}
)";

// Without normals the face normal comes from screen-space derivatives
// (flat shading).
const char* const kMeshFragment = R"(#version 330 core
in vec3 v_view_position;
in vec3 v_view_normal;
in float v_scalar;
void main() {
  vec3 n = vec3(0.0);
#ifdef LIT
#ifdef HAS_NORMALS
  n = v_view_normal;
#else
  n = cross(dFdx(v_view_position), dFdy(v_view_position));
#endif
#endif
  write_colour(shade(base_colour(v_scalar), n, v_view_position), v_view_position);
}
)";

// Impostor spheres, one per vertex (points) or per instance (a quad of
// four strip vertices): the vertex finds the sphere's exact screen
// rectangle (the tangent planes through the eye; orthographic: a circle)
// and its radius in pixels, and draws it only in its pass's pixel range
// [u_pixel_min, u_pixel_max):
//   SPHERE_LOD     small spheres (level of detail): a round point at the
//                  sphere's nearest depth, its normal from the point's
//                  own coordinates (no per-pixel depth: a depth error
//                  under the sphere's radius, under 2 px on the screen);
//   SPHERE_SPRITE  a point sprite covering the rectangle;
//   SPHERE_QUAD    a quad of the rectangle (large spheres: points have a
//                  size limit and vanish whole when their centre leaves
//                  the picture; quads clip like triangles).
// Sprites and quads cast the pixel's ray against the sphere in the
// fragment shader: the hit's normal, colour and depth (so spheres cut
// walls and each other), or nothing (discard), exactly as picking does.
const char* const kSphereVertex = R"(#version 330 core
layout(location = 0) in vec4 a_sphere;
layout(location = 1) in float a_scalar;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec2 u_viewport;
uniform float u_pixel_min;
uniform float u_pixel_max;
#if defined(SPHERE_LOD)
flat out vec4 v_lod;  // shaded colour, view-space z
#else
flat out vec3 v_centre;
flat out float v_radius;
flat out float v_scalar;
#endif
void cull() {
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
  gl_PointSize = 1.0;
}
// The tangents from the eye to the circle (centre a across, d ahead,
// radius r) as slopes across/ahead, in NDC after `scale`.
vec2 tangents(float a, float d, float r, float scale) {
  float k = r * sqrt(max(a * a + d * d - r * r, 0.0));
  float e = d * d - r * r;
  return vec2((a * d - k) / e, (a * d + k) / e) * scale;
}
void main() {
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float r = a_sphere.w;
  bool orthographic = u_projection[3][3] == 1.0;
  vec2 lo, hi;
  vec3 front;
  if (orthographic) {
    vec2 middle = (u_projection * vec4(c, 1.0)).xy;
    vec2 extent = r * vec2(u_projection[0][0], u_projection[1][1]);
    lo = middle - extent;
    hi = middle + extent;
    front = c + vec3(0.0, 0.0, r);
  } else {
    float d = -c.z;
    if (d <= r * 1.001) {  // the eye inside or level with it: not drawn
      cull();
      return;
    }
    vec2 x = tangents(c.x, d, r, u_projection[0][0]);
    vec2 y = tangents(c.y, d, r, u_projection[1][1]);
    lo = vec2(x.x, y.x);
    hi = vec2(x.y, y.y);
    front = c * (1.0 - r / length(c));
  }
  vec2 pixels = (hi - lo) * 0.5 * u_viewport;
  float radius_pixels = 0.5 * max(pixels.x, pixels.y);
  if (radius_pixels < u_pixel_min || radius_pixels >= u_pixel_max) {
    cull();
    return;
  }
  vec4 clip = u_projection * vec4(front, 1.0);
  float depth = clamp(clip.z / clip.w, -1.0, 1.0);
#if defined(SPHERE_LOD)
  // Each point's setup costs a software renderer per value it carries:
  // one, shaded here as the sphere's middle.
  v_lod = vec4(shade(base_colour(a_scalar), -c, c), c.z);
#else
  v_centre = c;
  v_radius = r;
  v_scalar = a_scalar;
#endif
#if defined(SPHERE_QUAD)
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  gl_Position = vec4(mix(lo, hi, corner), depth, 1.0);
#else
  gl_Position = vec4(0.5 * (lo + hi), depth, 1.0);
#if defined(SPHERE_LOD)
  gl_PointSize = max(2.0 * radius_pixels, 1.0);
#else
  gl_PointSize = 2.0 * radius_pixels + 1.0;
#endif
#endif
}
)";

const char* const kSphereFragment = R"(#version 330 core
#if defined(SPHERE_LOD)
flat in vec4 v_lod;
#else
flat in vec3 v_centre;
flat in float v_radius;
flat in float v_scalar;
#endif
uniform mat4 u_projection;
uniform mat4 u_inverse_projection;
uniform vec2 u_viewport;
void main() {
#if defined(SPHERE_LOD)
  // Round from 4 px across (the corner pixels of smaller points lie inside
  // the circle anyway).
  vec2 across = gl_PointCoord * 2.0 - 1.0;
  if (dot(across, across) > 1.0) discard;
  write_colour(v_lod.rgb, vec3(0.0, 0.0, v_lod.w));
#else
  vec3 base = base_colour(v_scalar);
  // The pixel's ray in view space, from the near plane to the far plane.
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec4 near_point = u_inverse_projection * vec4(ndc, -1.0, 1.0);
  vec4 far_point = u_inverse_projection * vec4(ndc, 1.0, 1.0);
  vec3 origin = near_point.xyz / near_point.w;
  vec3 direction = normalize(far_point.xyz / far_point.w - origin);
  // Closest approach first, then back along the ray: no cancellation of
  // large squares when the sphere is small and far.
  vec3 to_centre = v_centre - origin;
  float along = dot(to_centre, direction);
  vec3 across = to_centre - along * direction;
  float miss = v_radius * v_radius - dot(across, across);
  if (miss < 0.0) discard;
  vec3 hit = origin + (along - sqrt(miss)) * direction;
  vec4 clip = u_projection * vec4(hit, 1.0);
  gl_FragDepth = clamp(clip.z / clip.w, -1.0, 1.0) * 0.5 + 0.5;
  write_colour(shade(base, hit - v_centre, hit), hit);
#endif
}
)";

// The transparent layers composited over the opaque picture: colour =
// sum(c a w) / sum(a w), coverage = 1 - revealage; blended with
// (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) onto every sample. Drawn with the
// full-screen triangle of kBackgroundVertex.
const char* const kCompositeFragment = R"(#version 330 core
uniform sampler2D u_accumulation;
uniform sampler2D u_weight;
out vec4 frag_colour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = texelFetch(u_accumulation, p, 0);
  float weight = texelFetch(u_weight, p, 0).r;
  if (sum.a >= 1.0) discard;  // nothing transparent here
  frag_colour = vec4(sum.rgb / max(weight, 1e-5), 1.0 - sum.a);
}
)";

// A full-screen triangle with a vertical gradient, on the far plane (the
// background fills what the opaque meshes leave; the composite pass draws
// it without the depth test).
const char* const kBackgroundVertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_height = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in float v_height;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag_colour;
void main() { frag_colour = vec4(mix(u_bottom, u_top, smoothstep(0.0, 1.0, v_height)), 1.0); }
)";

const char* const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform vec2 u_screen;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = vec4(a_position.x / u_screen.x * 2.0 - 1.0, 1.0 - a_position.y / u_screen.y * 2.0, 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_atlas;
out vec4 frag_colour;
void main() { frag_colour = v_colour * texture(u_atlas, v_uv); }
)";

namespace {

// The defines go right after the #version line, which must come first.
GLuint compile(GLenum type, const char* source, const std::string& defines, const std::string& what) {
  const std::string text(source);
  const std::size_t line_end = text.find('\n') + 1;
  const std::string full = text.substr(0, line_end) + defines + text.substr(line_end);
  const char* pointer = full.c_str();
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &pointer, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw Error("render engine: " + what + " shader does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

unsigned int build_program(const char* vertex, const char* fragment, const std::string& what,
                           const std::string& defines, const std::string& fragment_library,
                           const std::string& vertex_library) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, defines + vertex_library, what + " vertex");
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, defines + fragment_library, what + " fragment");
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw Error("render engine: " + what + " program does not link: " + log.data());
  }
  return program;
}

}  // namespace adit::render::gl
