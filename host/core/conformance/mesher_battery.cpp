// The mesher contract: whatever polylines come in (none, empty, NaN,
// repeated or collinear points, huge coordinates, very many points) a mesher
// returns a valid surface or throws adit::Error, never crashes or hangs
// (run in a child process); its triangles index valid nodes, none is
// degenerate, the same input gives the same output; and what it makes
// closes: an open tube's boundary loops capped by the host give a closed,
// consistently oriented surface of Euler characteristic 2, and a face made
// for each end of a host-built tube closes that tube.
#include "core/conformance/battery.h"
#include "core/conformance/isolated_call.h"
#include "core/mesh/surface_edges.h"
#include "core/mesh/surface_weld.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/mesher.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace adit::core::conformance {
namespace {

constexpr int kTimeoutSeconds = 60;

Polyline square(double x, double half, Vec3 offset = {}) {
  return {"square x=" + std::to_string(x), "conformance",
          {offset + Vec3{x, -half, -half}, offset + Vec3{x, half, -half}, offset + Vec3{x, half, half},
           offset + Vec3{x, -half, half}},
          true};
}

// Named input sets a mesher may or may not accept.
std::vector<std::pair<std::string, std::vector<Polyline>>> valid_inputs() {
  const Polyline path{"path", "conformance", {{0, 0, 0}, {12, 0, 0}}, false};
  return {{"one closed square", {square(0, 2)}},
          {"a closed square and a path", {square(0, 2), path}},
          {"three serial sections", {square(0, 2), square(5, 3), square(10, 2)}}};
}

std::vector<std::pair<std::string, std::vector<Polyline>>> garbage_inputs() {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Polyline many{"many", "", {}, true};
  for (int k = 0; k < 20000; ++k) {
    const double t = 2 * M_PI * k / 20000;
    many.points.push_back({0, 3 * std::cos(t) + 0.01 * std::sin(37 * t), 3 * std::sin(t)});
  }
  return {
      {"no polylines", {}},
      {"an empty polyline", {Polyline{"empty", "", {}, true}}},
      {"a single point", {Polyline{"point", "", {{1, 2, 3}}, true}}},
      {"repeated points", {Polyline{"same", "", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, true}}},
      {"collinear points", {Polyline{"line", "", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true}}},
      {"NaN coordinates", {Polyline{"nan", "", {{0, 0, 0}, {nan, 1, 0}, {0, 1, 1}}, true}}},
      {"infinite coordinates", {Polyline{"inf", "", {{0, 0, 0}, {inf, 1, 0}, {0, 1, 1}}, true}}},
      {"huge coordinates", {square(0, 2, {1e15, -1e15, 1e15}), square(5, 2, {1e15, -1e15, 1e15})}},
      {"a self-crossing polyline", {Polyline{"bow", "", {{0, 0, 0}, {0, 2, 2}, {0, 2, 0}, {0, 0, 2}}, true}}},
      {"20000 points", {many}},
      {"open and closed mixed", {square(0, 2), Polyline{"open", "", {{5, 0, 0}, {5, 1, 0}, {5, 1, 1}}, false}}},
  };
}

// "" when the surface is valid, else what is wrong.
std::string surface_problem(const TriangleSurface& s) {
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const Vec3 v = s.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return "node " + std::to_string(i) + " is not finite";
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& tri = s.triangles[t];
    for (auto i : tri) {
      if (i >= s.vertices.size()) return "triangle " + std::to_string(t) + " has node " + std::to_string(i) + " of " + std::to_string(s.vertices.size());
    }
    const Vec3 a = s.vertices[tri[0]], b = s.vertices[tri[1]], c = s.vertices[tri[2]];
    const Vec3 n = cross(b - a, c - a);
    const double l = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !(std::sqrt(dot(n, n)) > 1e-12 * l)) {
      return "triangle " + std::to_string(t) + " is degenerate";
    }
  }
  return {};
}

// Runs the mesher in a child process: "ok <problem>" / "error <message>".
std::string run_child(const ComponentFactory& make, const std::vector<Polyline>& inputs, const ParamValues& params) {
  const IsolatedOutcome out = run_isolated(
      [&]() -> std::string {
        auto mesher = make_as<Mesher>(make);
        SilentProgress progress;
        try {
          const TriangleSurface s = mesher->mesh(inputs, params, progress);
          return "ok " + surface_problem(s);
        } catch (const Error& e) {
          return std::string("error ") + e.what();
        } catch (const std::exception& e) {
          return std::string("foreign ") + e.what();
        }
      },
      kTimeoutSeconds);
  if (out.status == IsolatedOutcome::Status::Crashed) return "crashed " + out.text;
  if (out.status == IsolatedOutcome::Status::TimedOut) return "timed out";
  return out.text;
}

// Boundary loops of a surface, following open edges as their triangles run.
std::vector<std::vector<std::uint32_t>> boundary_loops(const TriangleSurface& s, bool& ok) {
  std::map<std::uint32_t, std::uint32_t> next;
  ok = true;
  for (const OpenEdge& e : open_edges(s)) {
    if (next.count(e.from)) ok = false;  // a node where two loops touch
    next[e.from] = e.to;
  }
  std::vector<std::vector<std::uint32_t>> loops;
  std::set<std::uint32_t> used;
  for (const auto& [start, unused] : next) {
    if (used.count(start)) continue;
    std::vector<std::uint32_t> loop;
    std::uint32_t v = start;
    while (!used.count(v) && next.count(v)) {
      used.insert(v);
      loop.push_back(v);
      v = next[v];
    }
    if (v != start) ok = false;
    loops.push_back(loop);
  }
  return loops;
}

long euler(const TriangleSurface& s) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::set<std::uint32_t> nodes;
  for (const Triangle& t : s.triangles) {
    for (int k = 0; k < 3; ++k) {
      nodes.insert(t[k]);
      edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    }
  }
  return static_cast<long>(nodes.size()) - static_cast<long>(edges.size()) + static_cast<long>(s.triangles.size());
}

// "" when every directed edge appears once with its reverse.
std::string closure_problem(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : s.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1 || !directed.count({e.second, e.first})) {
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " is open or inconsistently oriented";
    }
  }
  if (euler(s) != 2) return "Euler characteristic " + std::to_string(euler(s)) + ", not 2";
  return {};
}

// Caps each boundary loop by a fan from its centroid, run against the loop.
TriangleSurface capped(TriangleSurface s, const std::vector<std::vector<std::uint32_t>>& loops) {
  for (const auto& loop : loops) {
    Vec3 c;
    for (auto v : loop) c = c + (1.0 / loop.size()) * s.vertices[v];
    const auto centre = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.push_back(c);
    for (std::size_t k = 0; k < loop.size(); ++k) s.triangles.push_back({loop[(k + 1) % loop.size()], loop[k], centre});
  }
  return s;
}

void check_valid_inputs(const ComponentFactory& make, const ParamValues& defaults, Report& report) {
  int accepted = 0;
  for (const auto& [label, inputs] : valid_inputs()) {
    auto mesher = make_as<Mesher>(make);
    SilentProgress progress;
    TriangleSurface first, second;
    try {
      first = mesher->mesh(inputs, defaults, progress);
      second = mesher->mesh(inputs, defaults, progress);
    } catch (const Error&) {
      continue;  // not this mesher's kind of input
    }
    ++accepted;
    const std::string problem = surface_problem(first);
    report.expect(problem.empty(), "mesher: " + label + " gives valid, non-degenerate triangles", problem);
    bool same = first.triangles == second.triangles && first.vertices.size() == second.vertices.size();
    for (std::size_t i = 0; same && i < first.vertices.size(); ++i) same = first.vertices[i] == second.vertices[i];
    report.expect(same, "mesher: " + label + " gives the same mesh twice", "two runs differ");
    if (!problem.empty() || first.triangles.empty()) continue;
    bool simple = true;
    const auto loops = boundary_loops(first, simple);
    if (loops.empty() || !simple) continue;
    // A face (one loop, the input's own boundary) is checked below; a tube
    // or skin must close with caps on its ends.
    if (loops.size() >= 2) {
      const std::string closure = closure_problem(capped(first, loops));
      report.expect(closure.empty(), "mesher: " + label + " makes a tube that closes with caps on its ends", closure);
    }
  }
  report.expect(accepted > 0, "mesher: accepts one of the standard inputs",
                "refused a closed square, a square and a path, and three sections");
}

// For a facer: faces for both ends of a host-made square tube close it.
void check_faces_close_a_tube(const ComponentFactory& make, const ParamValues& defaults, Report& report) {
  TriangleSurface tube;
  const Polyline a = square(0, 2), b = square(6, 2);
  tube.vertices = a.points;
  tube.vertices.insert(tube.vertices.end(), b.points.begin(), b.points.end());
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t n = (k + 1) % 4;
    tube.triangles.push_back({k, n, 4 + n});
    tube.triangles.push_back({k, 4 + n, 4 + k});
  }
  auto mesher = make_as<Mesher>(make);
  SilentProgress progress;
  std::vector<TriangleSurface> parts{tube};
  try {
    for (const Polyline& end : {a, b}) parts.push_back(mesher->mesh({end}, defaults, progress));
  } catch (const Error&) {
    return;  // not a facer
  }
  bool simple = true;
  if (boundary_loops(parts[1], simple).size() != 1 || !simple) return;  // not a face of that boundary
  TriangleSurface closed = weld_parts(parts, 1e-9);
  orient_outward(closed);  // the face's side is a parameter, not the contract
  const std::string problem = closure_problem(closed);
  report.expect(problem.empty(), "mesher: faces made for both ends close a tube", problem);
}

void run_mesher_battery(const ComponentFactory& make, const BatteryContext&, Report& report) {
  const ParamValues defaults = default_values(make_as<Mesher>(make)->parameters());
  std::string crashes;
  for (const auto& [label, inputs] : garbage_inputs()) {
    const std::string outcome = run_child(make, inputs, defaults);
    const bool fine = outcome == "ok " || outcome.rfind("error ", 0) == 0;
    if (!fine) crashes += (crashes.empty() ? "" : "; ") + label + ": " + outcome;
  }
  report.expect(crashes.empty(), "mesher: bad polylines give a valid surface or adit::Error, never a crash", crashes);
  check_valid_inputs(make, defaults, report);
  check_faces_close_a_tube(make, defaults, report);
}

BatteryRegistration reg(Kind::Mesher, "mesher", run_mesher_battery);

}  // namespace
}  // namespace adit::core::conformance
