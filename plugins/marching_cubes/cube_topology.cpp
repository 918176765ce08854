#include "cube_topology.h"

namespace adit::marching_cubes {
namespace {

int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) || (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  return -1;
}

// Directed segments on every face: from where a counter-clockwise walk
// crosses from high to low, to where it crosses back. With the surface
// normal pointing to high values this orientation makes the loops
// counter-clockwise about the normal (right-hand rule).
std::vector<std::uint8_t> triangulate(unsigned high, unsigned decisions) {
  int next[12];
  for (int& n : next) n = -1;
  for (int f = 0; f < 6; ++f) {
    const auto& c = kFaceCorners[f];
    int down[2], up[2];  // crossings by position on the walk
    int down_pos[2], up_pos[2];
    int nd = 0, nu = 0;
    for (int n = 0; n < 4; ++n) {
      const bool h0 = (high >> c[n]) & 1, h1 = (high >> c[(n + 1) % 4]) & 1;
      if (h0 == h1) continue;
      const int e = edge_between(c[n], c[(n + 1) % 4]);
      if (h0) { down_pos[nd] = n; down[nd++] = e; }
      else { up_pos[nu] = n; up[nu++] = e; }
    }
    if (nd == 1) {
      next[down[0]] = up[0];
    } else if (nd == 2) {
      const bool join_high = (decisions >> f) & 1;
      for (int d = 0; d < 2; ++d) {
        // The up-crossing that follows (join_high: cut off the low corner)
        // or precedes (cut off the high corner) this down-crossing.
        int best = -1, best_gap = 5;
        for (int u = 0; u < 2; ++u) {
          const int gap = join_high ? (up_pos[u] - down_pos[d] + 4) % 4 : (down_pos[d] - up_pos[u] + 4) % 4;
          if (gap < best_gap) { best_gap = gap; best = u; }
        }
        next[down[d]] = up[best];
      }
    }
  }
  std::vector<std::uint8_t> triangles;
  bool used[12] = {};
  for (int start = 0; start < 12; ++start) {
    if (next[start] < 0 || used[start]) continue;
    std::vector<int> loop;
    for (int e = start; !used[e]; e = next[e]) {
      used[e] = true;
      loop.push_back(e);
    }
    for (std::size_t n = 1; n + 1 < loop.size(); ++n) {
      triangles.push_back(static_cast<std::uint8_t>(loop[0]));
      triangles.push_back(static_cast<std::uint8_t>(loop[n]));
      triangles.push_back(static_cast<std::uint8_t>(loop[n + 1]));
    }
  }
  return triangles;
}

}  // namespace

bool face_is_ambiguous(unsigned high, int face) {
  const auto& c = kFaceCorners[face];
  const bool h0 = (high >> c[0]) & 1, h1 = (high >> c[1]) & 1, h2 = (high >> c[2]) & 1, h3 = (high >> c[3]) & 1;
  return h0 == h2 && h1 == h3 && h0 != h1;
}

CaseTable::CaseTable() {
  offset_.reserve(256 * 64 + 1);
  offset_.push_back(0);
  for (unsigned high = 0; high < 256; ++high) {
    for (int f = 0; f < 6; ++f)
      if (face_is_ambiguous(high, f)) ambiguous_[high] |= 1u << f;
    for (unsigned decisions = 0; decisions < 64; ++decisions) {
      const auto tris = triangulate(high, decisions);
      edges_.insert(edges_.end(), tris.begin(), tris.end());
      offset_.push_back(static_cast<std::uint32_t>(edges_.size()));
    }
  }
}

const CaseTable& case_table() {
  static const CaseTable table;
  return table;
}

}  // namespace adit::marching_cubes
