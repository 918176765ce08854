// The handshake record every plugin carries in its ELF section
// ".adit_plugin". The host reads it from the file before loading the
// library, so a plugin built for another SDK, or with another data layout, is
// refused without any of its code running.
#pragma once

#include <adit/failure_criterion.h>
#include <adit/grid.h>
#include <adit/importer.h>
#include <adit/parameters.h>
#include <adit/render_geometry.h>
#include <adit/solver.h>
#include <adit/version.h>

#include <cstdint>
#include <string>
#include <vector>

namespace adit {

constexpr char kPluginMagic[8] = {'A', 'D', 'I', 'T', 'P', 'L', 'G', '1'};
constexpr int kLayoutSlots = 10;

// sizeof of the types that cross the plugin boundary, as this compiler and
// standard library lay them out (the spirit of IMGUI_CHECKVERSION).
struct LayoutSignature {
  std::uint32_t slot[kLayoutSlots];
};

constexpr LayoutSignature current_layout() {
  return {{static_cast<std::uint32_t>(sizeof(std::string)),
           static_cast<std::uint32_t>(sizeof(std::vector<double>)),
           static_cast<std::uint32_t>(sizeof(Vec3)),
           static_cast<std::uint32_t>(sizeof(Polyline)),
           static_cast<std::uint32_t>(sizeof(TriangleSurface)),
           static_cast<std::uint32_t>(sizeof(Grid3D)),
           static_cast<std::uint32_t>(sizeof(ParamValue)),
           static_cast<std::uint32_t>(sizeof(ParamDesc)),
           static_cast<std::uint32_t>(sizeof(RenderGeometry)),
           static_cast<std::uint32_t>(sizeof(SolveProblem))}};
}

// Fixed-size, constant-initialized: it is bytes in the file, not code.
struct PluginInfo {
  char magic[8];
  std::uint32_t sdk_major;
  std::uint32_t sdk_minor;
  LayoutSignature layout;
  char id[64];        // "adit.surface-io"
  char name[96];      // "Surface importer (OBJ, STL, OFF)"
  char version[32];   // the plugin's own version, "1.0.0"
  char kinds[96];     // comma-separated kind names, "importer,mesher"
};

}  // namespace adit
