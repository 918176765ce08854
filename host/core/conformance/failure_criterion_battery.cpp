// The failure-criterion contract: parameters in range are accepted and out
// of range refused with an adit::Error naming the parameter; sigma1f is
// defined from the tensile limit up, non-decreasing and never below sigma3;
// both strength factor methods give SF = 1 on the envelope (and < 1 only
// beyond it); a closed-form failure circle agrees with the host's numerical
// one; a criterion in which sigma2 matters gets the checks of its margin
// too (polyaxial_checks.h). The envelope checks run in a child process
// (run_isolated), so a criterion that crashes or hangs fails a check instead
// of ending the run.
#include "core/conformance/battery.h"
#include "core/conformance/isolated_call.h"
#include "core/conformance/polyaxial_checks.h"
#include "core/plugins/parameter_parsing.h"
#include "core/strength/failure_circle.h"
#include "core/strength/principal_margin.h"
#include "core/strength/strength_factor.h"

#include <adit/failure_criterion.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace adit::core::conformance {
namespace {

constexpr int kTimeoutSeconds = 30;  // a few thousand evaluations take milliseconds
constexpr int kSamples = 241;
// SF on the envelope is a quotient of values found to ~1e-15 relative; 1e-6
// allows for criteria whose own formula loses digits (pow near the tensile
// limit) without letting a wrong envelope or circle pass.
constexpr double kEnvelopeTolerance = 1e-6;

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

bool mentions(const std::string& message, const std::string& name) {
  return message.find(name) != std::string::npos;
}

// --- parameters -------------------------------------------------------------

// configure() with one parameter changed: "" when accepted, otherwise why not.
std::string try_configure(const FailureCriterion& criterion, ParamValues values) {
  try {
    if (!criterion.configure(values)) return "configure() returned no envelope";
    return {};
  } catch (const Error& e) {
    return std::string("adit::Error: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("not an adit::Error: ") + e.what();
  }
}

void check_parameters(const FailureCriterion& criterion, Report& report) {
  const std::vector<ParamDesc> descs = criterion.parameters();
  const ParamValues defaults = default_values(descs);
  const std::string at_defaults = try_configure(criterion, defaults);
  report.expect(at_defaults.empty(), "failure criterion: the default parameters are accepted", at_defaults);

  std::string accepted_problem, refused_problem;
  for (const ParamDesc& d : descs) {
    if (d.type != ParamType::Real && d.type != ParamType::Integer) continue;
    std::vector<double> inside, outside;
    for (double bound : {d.min, d.max}) {
      if (!std::isfinite(bound)) continue;
      inside.push_back(bound);
      const double step = d.type == ParamType::Integer ? 1.0 : 0.01 * std::max(1.0, std::abs(bound));
      outside.push_back(bound == d.min ? bound - step : bound + step);
    }
    if (d.type == ParamType::Real) outside.push_back(std::numeric_limits<double>::quiet_NaN());
    for (double v : inside) {
      ParamValues values = defaults;
      values.set(d.name, d.type == ParamType::Integer ? ParamValue(static_cast<long long>(v)) : ParamValue(v));
      const std::string why = try_configure(criterion, values);
      if (!why.empty() && accepted_problem.empty())
        accepted_problem = "'" + d.name + "' = " + number(v) + " refused: " + why;
    }
    for (double v : outside) {
      ParamValues values = defaults;
      values.set(d.name, d.type == ParamType::Integer ? ParamValue(static_cast<long long>(v)) : ParamValue(v));
      const std::string why = try_configure(criterion, values);
      std::string problem;
      if (why.empty()) problem = "accepted";
      else if (why.rfind("adit::Error: ", 0) != 0) problem = why;
      else if (!mentions(why, d.name)) problem = "refused without naming it: " + why;
      if (!problem.empty() && refused_problem.empty())
        refused_problem = "'" + d.name + "' = " + number(v) + ": " + problem;
    }
  }
  report.expect(accepted_problem.empty(), "failure criterion: each range end is accepted", accepted_problem);
  report.expect(refused_problem.empty(),
                "failure criterion: values out of range are refused with an adit::Error naming the parameter",
                refused_problem);
}

// --- the envelope -------------------------------------------------------------

struct Sample {
  double sigma3, sigma1f;
};

class EnvelopeChecks {
 public:
  EnvelopeChecks(const FailureEnvelope& envelope, Report& report) : envelope_(envelope), report_(report) {}

  void run() {
    const double ucs = envelope_.sigma1_at_failure(0.0);
    if (!report_.expect(std::isfinite(ucs) && ucs > 0.0,
                        "envelope: sigma1f(0), the unconfined strength, is positive and finite",
                        "sigma1f(0) = " + number(ucs)))
      return;
    scale_ = ucs;
    sample();
    check_domain();
    check_monotone();
    check_on_envelope();
    check_closed_form();
    if (const PolyaxialEnvelope* polyaxial = as_polyaxial(envelope_))
      check_polyaxial_envelope(*polyaxial, scale_, report_);
  }

 private:
  // sigma3 from -scale to 3 scale: tension, the unconfined point, confinement.
  void sample() {
    for (int i = 0; i < kSamples; ++i) {
      const double sigma3 = scale_ * (-1.0 + 4.0 * i / (kSamples - 1));
      samples_.push_back({sigma3, envelope_.sigma1_at_failure(sigma3)});
    }
  }

  bool defined(const Sample& s) const { return !std::isnan(s.sigma1f); }

  void check_domain() {
    // NaN is allowed only below a tensile limit: once defined, always defined.
    std::string problem;
    bool seen_defined = false;
    for (const Sample& s : samples_) {
      if (defined(s)) seen_defined = true;
      else if (seen_defined || s.sigma3 >= 0.0) {
        problem = "sigma1f(" + number(s.sigma3) + ") is NaN above a sigma3 where it is defined";
        break;
      }
      if (defined(s) && !(s.sigma1f >= s.sigma3 - 1e-12 * scale_)) {
        problem = "sigma1f(" + number(s.sigma3) + ") = " + number(s.sigma1f) + " is below sigma3";
        break;
      }
    }
    report_.expect(problem.empty(), "envelope: sigma1f is defined from the tensile limit up and never below sigma3",
                   problem);
  }

  void check_monotone() {
    std::string problem;
    for (std::size_t i = 1; i < samples_.size() && problem.empty(); ++i) {
      const Sample &a = samples_[i - 1], &b = samples_[i];
      if (defined(a) && defined(b) && b.sigma1f < a.sigma1f - 1e-12 * scale_)
        problem = "sigma1f(" + number(b.sigma3) + ") = " + number(b.sigma1f) + " < sigma1f(" + number(a.sigma3) +
                  ") = " + number(a.sigma1f);
    }
    report_.expect(problem.empty(), "envelope: sigma1f is non-decreasing in sigma3", problem);
  }

  void check_on_envelope() {
    std::string on, sides;
    for (const Sample& s : samples_) {
      if (!defined(s) || !std::isfinite(s.sigma1f) || s.sigma1f - s.sigma3 < 1e-6 * scale_) continue;
      for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio}) {
        const std::string label = std::string(strength_method_name(method)) + " at sigma3 = " + number(s.sigma3);
        const double sf = strength_factor(envelope_, s.sigma1f, s.sigma3, method).value;
        if (on.empty() && !(std::abs(sf - 1.0) <= kEnvelopeTolerance))
          on = label + ", sigma1 = sigma1f = " + number(s.sigma1f) + ": SF = " + number(sf);
        const double gap = s.sigma1f - s.sigma3;
        const double below = strength_factor(envelope_, s.sigma3 + 0.9 * gap, s.sigma3, method).value;
        const double above = strength_factor(envelope_, s.sigma3 + 1.1 * gap, s.sigma3, method).value;
        if (sides.empty() && !(below > 1.0 && above < 1.0))
          sides = label + ": SF inside = " + number(below) + ", beyond = " + number(above);
      }
    }
    report_.expect(on.empty(), "strength factor: SF = 1 on the envelope by both methods", on);
    report_.expect(sides.empty(), "strength factor: SF > 1 inside the envelope and < 1 beyond it, both methods",
                   sides);
  }

  void check_closed_form() {
    if (!envelope_.max_shear_at_mean(scale_)) {
      report_.pass("envelope: no closed-form failure circle (the host solves for it)");
      return;
    }
    std::string problem;
    for (const Sample& s : samples_) {
      const double p = s.sigma3 + 0.5 * scale_;
      const std::optional<double> closed = envelope_.max_shear_at_mean(p);
      const double numerical = failure_circle_radius_numerical(envelope_, p);
      const double tolerance = kEnvelopeTolerance * std::max(scale_, std::abs(numerical));
      if (!closed || !(std::abs(*closed - numerical) <= tolerance)) {
        problem = "mean stress " + number(p) + ": closed form " + (closed ? number(*closed) : "none") +
                  ", numerical " + number(numerical);
        break;
      }
    }
    report_.expect(problem.empty(), "envelope: the closed-form failure circle agrees with the numerical one",
                   problem);
  }

  const FailureEnvelope& envelope_;
  Report& report_;
  double scale_ = 1.0;
  std::vector<Sample> samples_;
};

void check_envelope(const FailureCriterion& criterion, Report& report) {
  std::unique_ptr<FailureEnvelope> first, second;
  try {
    const ParamValues defaults = default_values(criterion.parameters());
    first = criterion.configure(defaults);
    second = criterion.configure(defaults);
  } catch (const std::exception& e) {
    report.fail("envelope: configured with the default parameters", e.what());
    return;
  }
  if (!first || !second) {
    report.fail("envelope: configured with the default parameters", "configure() returned no envelope");
    return;
  }
  EnvelopeChecks(*first, report).run();
  auto equal = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  const PrincipalMargin first_margin(*first), second_margin(*second);
  bool same = true;
  for (int i = 0; i < kSamples && same; ++i) {
    const double sigma3 = -1.0 + 0.1 * i;
    same = equal(first->sigma1_at_failure(sigma3), second->sigma1_at_failure(sigma3)) &&
           equal(first_margin({sigma3 + 2.0, sigma3 + 1.0, sigma3}), second_margin({sigma3 + 2.0, sigma3 + 1.0, sigma3}));
  }
  report.expect(same, "envelope: two envelopes from the same parameters agree", "they differ");
}

// --- running it in a child process ---------------------------------------------

std::string serialized(const Report& report) {
  nlohmann::json out = nlohmann::json::array();
  for (const CheckResult& r : report.results()) out.push_back({r.passed, r.check, r.detail});
  return out.dump();
}

void replay(const std::string& text, Report& report) {
  for (const auto& r : nlohmann::json::parse(text)) {
    if (r[0].get<bool>()) report.pass(r[1].get<std::string>(), r[2].get<std::string>());
    else report.fail(r[1].get<std::string>(), r[2].get<std::string>());
  }
}

void run_failure_criterion_battery(const ComponentFactory& make, const BatteryContext&, Report& report) {
  std::shared_ptr<FailureCriterion> criterion = make_as<FailureCriterion>(make);
  const IsolatedOutcome outcome = run_isolated(
      [&]() -> std::string {
        Report local;
        check_parameters(*criterion, local);
        check_envelope(*criterion, local);
        return serialized(local);
      },
      kTimeoutSeconds);
  const std::string check = "failure criterion: the checks run without crashing or hanging";
  if (outcome.status != IsolatedOutcome::Status::Finished) {
    report.fail(check, "the criterion " + outcome.text);
    return;
  }
  try {
    replay(outcome.text, report);
    report.pass(check);
  } catch (const std::exception&) {
    report.fail(check, outcome.text);  // "uncaught exception: ..." from the child
  }
}

BatteryRegistration registration(Kind::FailureCriterion, "failure-criterion", run_failure_criterion_battery);

}  // namespace
}  // namespace adit::core::conformance
