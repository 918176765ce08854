#include <adit/viz/axes.h>

#include <adit/error.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace adit {
namespace {

// Unit vector of a world direction in east, north, up components.
Vec3 enu_vector(WorldDirection d) {
  switch (d) {
    case WorldDirection::East: return {1, 0, 0};
    case WorldDirection::North: return {0, 1, 0};
    case WorldDirection::Up: return {0, 0, 1};
    case WorldDirection::West: return {-1, 0, 0};
    case WorldDirection::South: return {0, -1, 0};
    case WorldDirection::Down: return {0, 0, -1};
  }
  return {};
}

// 0 east-west, 1 north-south, 2 up-down.
int world_line(WorldDirection d) { return static_cast<int>(d) % 3; }

void require_valid(const Axes& axes) {
  if (!is_valid(axes))
    throw Error("axes: x, y and z must each lie along a different one of east-west, "
                "north-south, up-down");
}

}  // namespace

const char* direction_name(WorldDirection direction) {
  switch (direction) {
    case WorldDirection::East: return "east";
    case WorldDirection::North: return "north";
    case WorldDirection::Up: return "up";
    case WorldDirection::West: return "west";
    case WorldDirection::South: return "south";
    case WorldDirection::Down: return "down";
  }
  return "?";
}

std::optional<WorldDirection> parse_direction(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (WorldDirection d : {WorldDirection::East, WorldDirection::North, WorldDirection::Up,
                           WorldDirection::West, WorldDirection::South, WorldDirection::Down})
    if (lower == direction_name(d)) return d;
  return std::nullopt;
}

bool operator==(const Axes& a, const Axes& b) { return a.xyz == b.xyz; }

bool is_valid(const Axes& axes) {
  bool used[3] = {false, false, false};
  for (WorldDirection d : axes.xyz) {
    if (used[world_line(d)]) return false;
    used[world_line(d)] = true;
  }
  return true;
}

bool is_right_handed(const Axes& axes) {
  Vec3 x = enu_vector(axes.xyz[0]), y = enu_vector(axes.xyz[1]), z = enu_vector(axes.xyz[2]);
  return dot(cross(x, y), z) > 0;
}

Vec3 to_enu(const Axes& axes, Vec3 p) {
  require_valid(axes);
  return p.x * enu_vector(axes.xyz[0]) + p.y * enu_vector(axes.xyz[1]) +
         p.z * enu_vector(axes.xyz[2]);
}

Vec3 from_enu(const Axes& axes, Vec3 enu) {
  require_valid(axes);
  // The axis vectors are orthonormal, so the inverse is the transpose.
  return {dot(enu, enu_vector(axes.xyz[0])), dot(enu, enu_vector(axes.xyz[1])),
          dot(enu, enu_vector(axes.xyz[2]))};
}

Vec3 file_to_model(const Axes& file_axes, const Axes& model_axes, Vec3 p) {
  return from_enu(model_axes, to_enu(file_axes, p));
}

Vec3 model_to_file(const Axes& file_axes, const Axes& model_axes, Vec3 p) {
  return from_enu(file_axes, to_enu(model_axes, p));
}

bool mapping_mirrors(const Axes& file_axes, const Axes& model_axes) {
  return is_right_handed(file_axes) != is_right_handed(model_axes);
}

VerticalAxis vertical_axis(const Axes& axes) {
  for (int i = 0; i < 3; ++i) {
    if (axes.xyz[i] == WorldDirection::Up) return {i, 1};
    if (axes.xyz[i] == WorldDirection::Down) return {i, -1};
  }
  throw Error("axes: no axis is up or down");
}

// [SECTION] File axis mappings

namespace {

Error mapping_error(const std::string& text, const std::string& why) {
  return Error("axis mapping '" + text + "': " + why);
}

bool is_separator(char c) { return c == ' ' || c == ',' || c == '\t'; }

// True when the text is written with x, y, z and signs only ("y x -z").
bool is_letter_form(const std::string& text) {
  for (char c : text) {
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!is_separator(lower) && lower != '+' && lower != '-' && (lower < 'x' || lower > 'z'))
      return false;
  }
  return true;
}

FileAxisMapping parse_letter_form(const std::string& text) {
  FileAxisMapping m;
  int count = 0;
  bool used[3] = {false, false, false};
  int sign = 1;
  for (char c : text) {
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (is_separator(lower) || lower == '+') continue;
    if (lower == '-') {
      sign = -sign;
      continue;
    }
    if (count == 3) throw mapping_error(text, "expected three axes");
    const int axis = lower - 'x';
    if (used[axis]) throw mapping_error(text, std::string("axis ") + c + " used twice");
    used[axis] = true;
    m.source[static_cast<std::size_t>(count)] = axis;
    m.sign[static_cast<std::size_t>(count)] = sign;
    sign = 1;
    ++count;
  }
  if (count != 3) throw mapping_error(text, "expected three axes");
  return m;
}

// "north,east,down": the world direction of file x, y and z.
FileAxisMapping parse_direction_form(const std::string& text, const Axes& model_axes) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text + ",") {
    if (!is_separator(c)) {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (words.size() != 3)
    throw mapping_error(text, "expected three axes: x, y, z with optional signs (\"y x -z\") or "
                              "three world directions (\"north,east,down\")");
  Axes file_axes;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<WorldDirection> d = parse_direction(words[i]);
    if (!d)
      throw mapping_error(text, "'" + words[i] + "' is neither x, y, z nor one of east, north, "
                                "up, west, south, down");
    file_axes.xyz[i] = *d;
  }
  if (!is_valid(file_axes))
    throw mapping_error(text, "each of east-west, north-south and up-down must be used once");
  return file_axis_mapping(file_axes, model_axes);
}

}  // namespace

bool operator==(const FileAxisMapping& a, const FileAxisMapping& b) {
  return a.source == b.source && a.sign == b.sign;
}

FileAxisMapping parse_file_axis_mapping(const std::string& text, const Axes& model_axes) {
  return is_letter_form(text) ? parse_letter_form(text) : parse_direction_form(text, model_axes);
}

FileAxisMapping file_axis_mapping(const Axes& file_axes, const Axes& model_axes) {
  FileAxisMapping m;
  const Vec3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int j = 0; j < 3; ++j) {
    // File axis j lands on exactly one model axis, with sign +1 or -1.
    const Vec3 image = file_to_model(file_axes, model_axes, unit[j]);
    const double c[3] = {image.x, image.y, image.z};
    for (std::size_t i = 0; i < 3; ++i)
      if (c[i] != 0) {
        m.source[i] = j;
        m.sign[i] = c[i] > 0 ? 1 : -1;
      }
  }
  return m;
}

std::string mapping_text(const FileAxisMapping& mapping) {
  std::string text;
  for (std::size_t i = 0; i < 3; ++i) {
    if (i) text += ' ';
    if (mapping.sign[i] < 0) text += '-';
    text += static_cast<char>('x' + mapping.source[i]);
  }
  return text;
}

Vec3 to_model(const FileAxisMapping& m, Vec3 p) {
  const double f[3] = {p.x, p.y, p.z};
  return {m.sign[0] * f[m.source[0]], m.sign[1] * f[m.source[1]], m.sign[2] * f[m.source[2]]};
}

Vec3 to_file(const FileAxisMapping& m, Vec3 p) {
  const double model[3] = {p.x, p.y, p.z};
  double f[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i) f[m.source[i]] = m.sign[i] * model[i];
  return {f[0], f[1], f[2]};
}

bool mirrors(const FileAxisMapping& m) {
  // Determinant of a signed permutation: product of signs times the parity.
  int inversions = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      if (m.source[i] > m.source[j]) ++inversions;
  return m.sign[0] * m.sign[1] * m.sign[2] * (inversions % 2 ? -1 : 1) < 0;
}

bool is_identity(const FileAxisMapping& m) { return m == FileAxisMapping{}; }

}  // namespace adit
