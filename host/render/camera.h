// The viewport camera: orbits a target point (turntable about the world up
// axis), pans, zooms, fits a bounding box, and jumps to view presets.
// Directions of the world come from an AxisFrame so presets stay right when
// a model's x, y, z are not east, north, up.
#pragma once

#include "render/bounds.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace adit::render {

// plan: looking down, north up the screen. north / east / south / west:
// looking horizontally towards that direction. iso: from the south-west,
// above, looking north-east and down.
enum class ViewPreset { Plan, North, East, South, West, Iso };

const char* view_name(ViewPreset preset);
std::optional<ViewPreset> parse_view(const std::string& name);  // case-insensitive
const std::vector<ViewPreset>& all_views();

// Unit vectors of east, north and up in scene coordinates.
struct AxisFrame {
  glm::vec3 east{1, 0, 0};
  glm::vec3 north{0, 1, 0};
  glm::vec3 up{0, 0, 1};
};

// Perspective for 3D views; orthographic for plan and section views, where
// distances on the screen must read the same at every depth.
enum class Projection { Perspective, Orthographic };

class Camera {
 public:
  Camera();

  void set_axes(const AxisFrame& axes);
  const AxisFrame& axes() const { return axes_; }

  // Orbit by angles in radians: yaw about the world up axis, pitch about the
  // camera's right axis.
  void orbit(float yaw, float pitch);
  // Pan by a fraction of the view height (dx right, dy up on screen).
  void pan(float dx, float dy);
  // factor > 1 moves closer.
  void zoom(float factor);
  // Places the target at the box centre and backs off until the whole box
  // is inside the view for this aspect ratio (width / height).
  void fit(const Bounds& bounds, float aspect);
  // Looks along the preset's direction; keeps target and distance. Plan
  // and the four horizontal presets become orthographic, iso perspective.
  void set_view(ViewPreset preset);
  // Looks along `direction` (scene coordinates), screen-up as near world up
  // as it can be (north when looking straight down or up); orthographic: a
  // section along a cutting plane's normal.
  void look_along(glm::vec3 direction);
  void set_projection(Projection projection) { projection_ = projection; }
  Projection projection() const { return projection_; }
  bool orthographic() const { return projection_ == Projection::Orthographic; }
  // Half the view's height at the target, in scene units (both projections).
  float half_height() const;

  glm::vec3 target() const { return target_; }
  float distance() const { return distance_; }
  glm::vec3 eye() const;
  glm::vec3 forward() const;  // unit view direction
  glm::vec3 up() const;       // unit screen-up direction
  glm::vec3 right() const;
  float vertical_fov() const { return fov_y_; }  // radians

  glm::mat4 view_matrix() const;
  // Near and far planes enclose `bounds` (or a range around the target).
  glm::mat4 projection_matrix(float aspect, const Bounds& bounds) const;
  // Rotation part only, for the axis triad.
  glm::mat3 rotation() const;

 private:
  AxisFrame axes_;
  glm::vec3 target_{0.0f};
  float distance_ = 10.0f;
  float fov_y_;
  glm::quat orientation_;  // camera to scene: camera looks along -z, up +y
  Projection projection_ = Projection::Perspective;
};

}  // namespace adit::render
