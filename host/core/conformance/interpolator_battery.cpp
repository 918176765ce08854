// The interpolator contract, on 80 scattered points in a 10 m box (and the
// same at a mine-sized offset of millions of metres): with the default
// parameters an interpolator fits them; one that claims exact() reproduces
// the data at the data points; every one reproduces a constant field;
// linear fields are checked too, a pass when reproduced, else a note (only
// some methods reproduce them; each plugin's own tests hold its claim) and a
// check that the values stay within the data's range inside the points'
// box; values are finite everywhere in and around the data; two fits of the
// same data agree bit for bit; two coinciding points are refused with an
// adit::Error naming both indices; mismatched sizes give an adit::Error and
// a cancelled Progress gives Cancelled. Each check runs in a child process
// (run_isolated), so a crash or a hang fails it instead of ending the run.
#include "core/conformance/battery.h"
#include "core/conformance/isolated_call.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/interpolator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

namespace adit::core::conformance {
namespace {

constexpr int kTimeoutSeconds = 60;
constexpr std::size_t kPoints = 80;
constexpr double kBox = 10.0;  // m
// Exact methods solve small dense systems or blend with weights: 1e-6 of
// the values' range allows their rounding, not a method that misses.
constexpr double kExactTolerance = 1e-6;
const Vec3 kMineOffset{512000.0, 6.9e6, -1500.0};  // UTM-sized

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// Deterministic scattered points: a fixed linear congruential sequence.
std::vector<Vec3> scattered_points(Vec3 offset = {}) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / static_cast<double>(1ull << 53);
  };
  std::vector<Vec3> points(kPoints);
  for (Vec3& p : points) {
    const double x = next(), y = next(), z = next();
    p = offset + Vec3{kBox * x, kBox * y, kBox * z};
  }
  return points;
}

double smooth_field(const Vec3& p) { return std::sin(p.x / 3.0) + std::cos(p.y / 4.0) + 0.2 * p.z; }

std::vector<double> values_of(const std::vector<Vec3>& points, const std::function<double(const Vec3&)>& field,
                              Vec3 offset = {}) {
  std::vector<double> v;
  for (const Vec3& p : points) v.push_back(field(p - offset));
  return v;
}

// Points in and around the data's box (a 9^3 lattice over 1.5 times it).
std::vector<Vec3> probe_points(Vec3 offset = {}, double margin = 0.25) {
  std::vector<Vec3> probes;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 9; ++k)
        probes.push_back(offset + Vec3{kBox * (-margin + (1 + 2 * margin) * i / 8.0),
                                       kBox * (-margin + (1 + 2 * margin) * j / 8.0),
                                       kBox * (-margin + (1 + 2 * margin) * k / 8.0)});
  return probes;
}

class CancelledProgress final : public Progress {
 public:
  void report(double, const std::string&) override {}
  bool cancelled() const override { return true; }
};

using Check = std::function<std::string(const Interpolator&, const ParamValues&)>;

// Runs the check on a fresh object in a child process: "" passes.
std::string isolated(const ComponentFactory& make, const Check& check) {
  const IsolatedOutcome out = run_isolated(
      [&]() -> std::string {
        try {
          auto interpolator = make_as<Interpolator>(make);
          const std::string problem = check(*interpolator, default_values(interpolator->parameters()));
          return problem.empty() ? "ok" : "problem " + problem;
        } catch (const Cancelled&) {
          return "problem unexpected Cancelled";
        } catch (const Error& e) {
          return std::string("problem adit::Error: ") + e.what();
        } catch (const std::exception& e) {
          return std::string("problem not an adit::Error: ") + e.what();
        }
      },
      kTimeoutSeconds);
  if (out.status == IsolatedOutcome::Status::Crashed) return "crashed: " + out.text;
  if (out.status == IsolatedOutcome::Status::TimedOut) return "no answer within " + std::to_string(kTimeoutSeconds) + " s";
  if (out.text == "ok") return {};
  return out.text.rfind("problem ", 0) == 0 ? out.text.substr(8) : out.text;
}

// The largest |s(p) - f(p)| over `at`, as "" when within tolerance, else a description.
std::string worst_miss(const Interpolant& s, const std::vector<Vec3>& at, const std::function<double(const Vec3&)>& f,
                       double tolerance, Vec3 offset = {}) {
  double worst = 0;
  Vec3 where{};
  for (const Vec3& p : at) {
    const double error = std::abs(s.value(p) - f(p - offset));
    if (!(error <= worst)) {
      worst = std::isnan(error) ? std::numeric_limits<double>::infinity() : error;
      where = p;
    }
  }
  if (worst <= tolerance) return {};
  return "error " + number(worst) + " (tolerance " + number(tolerance) + ") at (" + number(where.x) + ", " +
         number(where.y) + ", " + number(where.z) + ")";
}

std::string reproduces(const Interpolator& interpolator, const ParamValues& params,
                       const std::function<double(const Vec3&)>& field, const std::vector<Vec3>& at, Vec3 offset) {
  const std::vector<Vec3> points = scattered_points(offset);
  const std::vector<double> values = values_of(points, field, offset);
  SilentProgress progress;
  const auto s = interpolator.fit(points, values, params, progress);
  if (!s) return "fit() returned no interpolant";
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double scale = std::max({*hi - *lo, std::abs(*hi), std::abs(*lo), 1e-300});
  return worst_miss(*s, at.empty() ? points : at, field, kExactTolerance * scale, offset);
}

double linear_field(const Vec3& p) { return 3.0 + 0.5 * p.x - 0.25 * p.y + 0.125 * p.z; }

void check_linear(const ComponentFactory& make, Report& report) {
  const std::string exact = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    return reproduces(i, params, linear_field, probe_points({}, -0.3), {});
  });
  if (exact.empty()) {
    report.pass("interpolator: reproduces a linear field inside the data");
    return;
  }
  report.note("interpolator: does not reproduce linear fields exactly (" + exact +
              "); fine for methods whose theory does not promise it");
  const std::string bounded = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    const std::vector<double> values = values_of(points, linear_field);
    SilentProgress progress;
    const auto s = i.fit(points, values, params, progress);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const double slack = 0.5 * (*hi - *lo);
    for (const Vec3& p : probe_points({}, -0.3)) {
      const double v = s->value(p);
      if (!(v >= *lo - slack && v <= *hi + slack))
        return "value " + number(v) + " at (" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) +
               ") is far outside the data's range [" + number(*lo) + ", " + number(*hi) + "]";
    }
    return std::string();
  });
  report.expect(bounded.empty(), "interpolator: a linear field stays near the data's range inside the data",
                bounded);
}

void run_interpolator_battery(const ComponentFactory& make, const BatteryContext&, Report& report) {
  const bool exact = make_as<Interpolator>(make)->exact();

  const std::string fits = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    SilentProgress progress;
    return i.fit(points, values_of(points, smooth_field), params, progress) ? std::string()
                                                                             : "fit() returned no interpolant";
  });
  if (!report.expect(fits.empty(), "interpolator: fits 80 scattered points with the default parameters", fits))
    return;

  if (exact) {
    for (const Vec3 offset : {Vec3{}, kMineOffset}) {
      const std::string problem = isolated(make, [offset](const Interpolator& i, const ParamValues& params) {
        return reproduces(i, params, smooth_field, {}, offset);
      });
      report.expect(problem.empty(),
                    offset == Vec3{} ? "interpolator: exact() holds: reproduces the data at the data points"
                                     : "interpolator: exact() holds at mine coordinates (6.9e6 m northing)",
                    problem);
    }
  } else {
    report.note("interpolator: exact() is false; data reproduction not checked");
  }

  for (const Vec3 offset : {Vec3{}, kMineOffset}) {
    const std::string problem = isolated(make, [offset](const Interpolator& i, const ParamValues& params) {
      return reproduces(
          i, params, [](const Vec3&) { return 7.25; }, probe_points(offset), offset);
    });
    report.expect(problem.empty(),
                  offset == Vec3{} ? "interpolator: reproduces a constant field in and around the data"
                                   : "interpolator: reproduces a constant field at mine coordinates",
                  problem);
  }

  check_linear(make, report);

  const std::string finite = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    SilentProgress progress;
    const auto s = i.fit(points, values_of(points, smooth_field), params, progress);
    std::vector<Vec3> probes = probe_points({}, 1.0);
    probes.insert(probes.end(), points.begin(), points.end());
    for (const Vec3& p : probes)
      if (!std::isfinite(s->value(p)))
        return "value " + number(s->value(p)) + " at (" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ")";
    return std::string();
  });
  report.expect(finite.empty(), "interpolator: finite everywhere, from the data to three times its box", finite);

  const std::string same = isolated(make, [&make](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    const std::vector<double> values = values_of(points, smooth_field);
    SilentProgress progress;
    const auto a = i.fit(points, values, params, progress);
    const auto other = make_as<Interpolator>(make);
    const auto b = other->fit(points, values, params, progress);
    for (const Vec3& p : probe_points()) {
      const double va = a->value(p), vb = b->value(p);
      if (std::memcmp(&va, &vb, sizeof va) != 0)
        return "two fits differ at (" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + "): " + number(va) +
               " and " + number(vb);
    }
    return std::string();
  });
  report.expect(same.empty(), "interpolator: deterministic (two fits of the same data agree bit for bit)", same);

  const std::string duplicates = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    std::vector<Vec3> points = scattered_points();
    points[23] = points[7];
    SilentProgress progress;
    try {
      i.fit(points, values_of(points, smooth_field), params, progress);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {
      const std::string m = e.what();
      if (m.find("7") == std::string::npos || m.find("23") == std::string::npos)
        return "the adit::Error does not name points 7 and 23: " + m;
      return std::string();
    }
    return std::string("accepted points 7 and 23 at the same place");
  });
  report.expect(duplicates.empty(),
                "interpolator: coinciding points are refused with an adit::Error naming both indices", duplicates);

  const std::string sizes = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    std::vector<double> values = values_of(points, smooth_field);
    values.pop_back();
    SilentProgress progress;
    try {
      i.fit(points, values, params, progress);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error&) {
      return std::string();
    }
    return std::string("accepted 80 points with 79 values");
  });
  report.expect(sizes.empty(), "interpolator: more points than values gives an adit::Error", sizes);

  const std::string cancelled = isolated(make, [](const Interpolator& i, const ParamValues& params) {
    const std::vector<Vec3> points = scattered_points();
    CancelledProgress progress;
    try {
      i.fit(points, values_of(points, smooth_field), params, progress);
    } catch (const Cancelled&) {
      return std::string();
    }
    return std::string("fit() finished although the Progress was cancelled");
  });
  report.expect(cancelled.empty(), "interpolator: a cancelled Progress stops fit() with Cancelled", cancelled);
}

BatteryRegistration registration(Kind::Interpolator, "interpolator", run_interpolator_battery);

}  // namespace
}  // namespace adit::core::conformance
