#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace adit::render {
namespace {

struct ViewName {
  ViewPreset preset;
  const char* name;
};
constexpr ViewName kViewNames[] = {{ViewPreset::Plan, "plan"}, {ViewPreset::North, "north"},
                                   {ViewPreset::East, "east"}, {ViewPreset::South, "south"},
                                   {ViewPreset::West, "west"}, {ViewPreset::Iso, "iso"}};

// The rotation whose -z is `forward` and whose +y is as close to `up` as
// possible (up must not be parallel to forward).
glm::quat look_rotation(glm::vec3 forward, glm::vec3 up) {
  const glm::vec3 f = glm::normalize(forward);
  const glm::vec3 r = glm::normalize(glm::cross(f, up));
  const glm::vec3 u = glm::cross(r, f);
  glm::mat3 m(r, u, -f);  // columns: camera x, y, z in scene coordinates
  return glm::normalize(glm::quat_cast(m));
}

}  // namespace

const char* view_name(ViewPreset preset) {
  for (const ViewName& v : kViewNames)
    if (v.preset == preset) return v.name;
  return "iso";
}

std::optional<ViewPreset> parse_view(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ViewName& v : kViewNames)
    if (lower == v.name) return v.preset;
  return std::nullopt;
}

const std::vector<ViewPreset>& all_views() {
  static const std::vector<ViewPreset> views = {ViewPreset::Plan, ViewPreset::North,
                                                ViewPreset::East, ViewPreset::South,
                                                ViewPreset::West, ViewPreset::Iso};
  return views;
}

Camera::Camera() : fov_y_(glm::radians(30.0f)) {
  set_view(ViewPreset::Iso);
}

void Camera::set_axes(const AxisFrame& axes) {
  axes_ = axes;
  set_view(ViewPreset::Iso);
}

glm::vec3 Camera::forward() const {
  return glm::normalize(orientation_ * glm::vec3(0, 0, -1));
}
glm::vec3 Camera::up() const {
  return glm::normalize(orientation_ * glm::vec3(0, 1, 0));
}
glm::vec3 Camera::right() const {
  return glm::normalize(orientation_ * glm::vec3(1, 0, 0));
}
glm::vec3 Camera::eye() const {
  return target_ - forward() * distance_;
}
glm::mat3 Camera::rotation() const {
  return glm::mat3_cast(orientation_);
}

void Camera::orbit(float yaw, float pitch) {
  // Pitch first about the camera's own right axis, then yaw about world up:
  // a turntable, so the horizon stays level.
  const glm::quat pitch_q = glm::angleAxis(-pitch, right());
  const glm::quat candidate = glm::normalize(pitch_q * orientation_);
  // Refuse pitches that would tip the camera over the pole (screen-up would
  // point away from world up).
  if (glm::dot(candidate * glm::vec3(0, 1, 0), axes_.up) > 1e-3f) orientation_ = candidate;
  orientation_ = glm::normalize(glm::angleAxis(-yaw, axes_.up) * orientation_);
}

float Camera::half_height() const {
  return distance_ * std::tan(0.5f * fov_y_);
}

void Camera::pan(float dx, float dy) {
  const float view_height = 2.0f * half_height();
  target_ -= (right() * dx + up() * dy) * view_height;
}

void Camera::zoom(float factor) {
  if (factor > 0.0f && std::isfinite(factor)) distance_ = std::max(distance_ / factor, 1e-6f);
}

void Camera::fit(const Bounds& bounds, float aspect) {
  if (bounds.empty()) return;
  target_ = bounds.centre();
  // Back off until every corner is inside both fields of view: a corner at
  // offset o from the target, seen from distance d, is at depth d + o.f and
  // needs |o.r| <= (d + o.f) tan(half fov x), likewise for up.
  // The object fills 90% of the view: a margin off the edges.
  const float tan_y = 0.9f * std::tan(0.5f * fov_y_);
  const float tan_x = tan_y * std::max(aspect, 1e-3f);
  const glm::vec3 f = forward(), r = right(), u = up();
  float needed = 1e-6f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? bounds.max.x : bounds.min.x, i & 2 ? bounds.max.y : bounds.min.y,
                           i & 4 ? bounds.max.z : bounds.min.z);
    const glm::vec3 o = corner - target_;
    // Orthographic: the half-height must hold the corner at any depth.
    const float depth = orthographic() ? 0.0f : glm::dot(o, f);
    needed = std::max({needed, std::abs(glm::dot(o, r)) / tan_x - depth,
                       std::abs(glm::dot(o, u)) / tan_y - depth});
  }
  distance_ = std::max(needed, 1e-6f + bounds.radius() * 0.05f);
}

void Camera::set_view(ViewPreset preset) {
  const AxisFrame& a = axes_;
  projection_ = preset == ViewPreset::Iso ? Projection::Perspective : Projection::Orthographic;
  switch (preset) {
    case ViewPreset::Plan:
      orientation_ = look_rotation(-a.up, a.north);
      break;
    case ViewPreset::North:
      orientation_ = look_rotation(a.north, a.up);
      break;
    case ViewPreset::East:
      orientation_ = look_rotation(a.east, a.up);
      break;
    case ViewPreset::South:
      orientation_ = look_rotation(-a.north, a.up);
      break;
    case ViewPreset::West:
      orientation_ = look_rotation(-a.east, a.up);
      break;
    case ViewPreset::Iso:
      // From the south-west, 35 degrees above the horizon.
      orientation_ =
          look_rotation(glm::normalize(a.east + a.north) * std::cos(glm::radians(35.0f)) -
                            a.up * std::sin(glm::radians(35.0f)),
                        a.up);
      break;
  }
}

void Camera::look_along(glm::vec3 direction) {
  const float length = glm::length(direction);
  if (!(length > 0.0f) || !std::isfinite(length)) return;
  const glm::vec3 f = direction / length;
  // Straight down or up: north is screen-up, as in the plan view.
  const glm::vec3 up = std::abs(glm::dot(f, axes_.up)) > 0.999f ? axes_.north : axes_.up;
  orientation_ = look_rotation(f, up);
  projection_ = Projection::Orthographic;
}

glm::mat4 Camera::view_matrix() const {
  return glm::lookAt(eye(), target_, up());
}

glm::mat4 Camera::projection_matrix(float aspect, const Bounds& bounds) const {
  float near_plane = distance_ * 0.01f, far_plane = distance_ * 100.0f;
  if (!bounds.empty()) {
    // Depth range from the bounding sphere, so depth precision is spent on
    // the scene and nothing is clipped.
    const float depth = glm::dot(bounds.centre() - eye(), forward());
    const float radius = bounds.radius() * 1.01f + 1e-6f;
    far_plane = std::max(depth + radius, 1e-3f);
    // Orthographic: what lies behind the eye is in view too (no vanishing point).
    near_plane = orthographic() ? std::min(depth - radius, far_plane - 1e-3f)
                                : std::max(depth - radius, far_plane * 1e-4f);
  }
  aspect = std::max(aspect, 1e-3f);
  if (orthographic()) {
    const float h = half_height();
    return glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
  }
  return glm::perspective(fov_y_, aspect, near_plane, far_plane);
}

}  // namespace adit::render
