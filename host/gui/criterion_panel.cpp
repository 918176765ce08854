// The material's failure criterion: the "Failure criterion" section of the
// model settings (which criterion, its parameters from its ParamDesc list,
// every edit a SetMaterialCommand) and the envelope window, sigma1 against
// sigma3 with the picked point and its Mohr circle, so an engineer can check
// the parameters by eye. Compression positive, MPa.
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/param_form.h"

#include "core/analysis/document_analysis.h"
#include "core/document/commands.h"
#include "core/strength/envelope_curve.h"
#include "core/strength/material_strength.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adit::gui {
namespace {

// The envelope of the material's criterion, configured again only when the
// choice changes (configuring loads the component).
struct EnvelopeCache {
  std::optional<core::PluginChoice> choice;
  std::shared_ptr<const core::MaterialStrength> strength;
  std::string error;
};

const EnvelopeCache& material_envelope(App& app) {
  static EnvelopeCache cache;
  const auto& choice = app.document.settings().material.criterion;
  if (cache.choice == choice && (cache.strength || !cache.error.empty() || !choice)) return cache;
  cache = {choice, nullptr, ""};
  try {
    cache.strength = core::document_strength(app.registry, app.document.settings());
  } catch (const std::exception& e) {
    cache.error = e.what();
  }
  return cache;
}

// Picked sigma1 and sigma3 (compression positive), when the pick has both.
std::optional<std::pair<double, double>> picked_principal(const App& app) {
  const auto& values = app.viewport.picked_values();
  if (!values) return std::nullopt;
  std::optional<double> s1, s3;
  for (const auto& [name, value] : values->values) {
    if (name == "sigma1") s1 = value;
    if (name == "sigma3") s3 = value;
  }
  if (!s1 || !s3) return std::nullopt;
  return std::make_pair(*s1, *s3);
}

// A plot frame mapping data (x right, y up) into a screen rectangle.
struct Frame {
  ImVec2 lo, hi;
  double x0, x1, y0, y1;
  ImVec2 at(double x, double y) const {
    return ImVec2(float(lo.x + (x - x0) / (x1 - x0) * (hi.x - lo.x)),
                  float(hi.y - (y - y0) / (y1 - y0) * (hi.y - lo.y)));
  }
};

Frame draw_axes(ImDrawList* draw, ImVec2 size, double x0, double x1, double y0, double y1, const char* x_label,
                const char* y_label) {
  const float pad = ImGui::GetFontSize() * 2.5f;
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  Frame f{ImVec2(corner.x + pad, corner.y + ImGui::GetFontSize()), ImVec2(corner.x + size.x, corner.y + size.y - pad),
          x0, x1, y0, y1};
  ImGui::Dummy(size);
  const ImU32 axis = IM_COL32(160, 160, 160, 255), text = IM_COL32(220, 220, 220, 255);
  draw->AddRect(f.lo, f.hi, axis);
  if (x0 < 0.0 && x1 > 0.0) draw->AddLine(f.at(0.0, y0), f.at(0.0, y1), IM_COL32(100, 100, 100, 255));
  if (y0 < 0.0 && y1 > 0.0) draw->AddLine(f.at(x0, 0.0), f.at(x1, 0.0), IM_COL32(100, 100, 100, 255));
  char buffer[32];
  const float h = ImGui::GetFontSize();
  std::snprintf(buffer, sizeof buffer, "%.3g", x0);
  draw->AddText(ImVec2(f.lo.x, f.hi.y + 2.0f), text, buffer);
  std::snprintf(buffer, sizeof buffer, "%.3g", x1);
  draw->AddText(ImVec2(f.hi.x - ImGui::CalcTextSize(buffer).x, f.hi.y + 2.0f), text, buffer);
  std::snprintf(buffer, sizeof buffer, "%.3g", y0);
  draw->AddText(ImVec2(corner.x, f.hi.y - h), text, buffer);
  std::snprintf(buffer, sizeof buffer, "%.3g", y1);
  draw->AddText(ImVec2(corner.x, f.lo.y), text, buffer);
  draw->AddText(ImVec2((f.lo.x + f.hi.x - ImGui::CalcTextSize(x_label).x) * 0.5f, f.hi.y + 2.0f), text, x_label);
  draw->AddText(ImVec2(f.lo.x + 4.0f, corner.y), text, y_label);
  return f;
}

void envelope_plot(const FailureEnvelope& envelope, const std::optional<std::pair<double, double>>& picked) {
  const double limit = core::tensile_limit(envelope);
  // From the tensile limit up to well past the picked state (or a span
  // that shows the curve's shape when nothing is picked).
  double top = std::isfinite(limit) ? std::max(20.0, 4.0 * std::abs(limit)) : 20.0;
  if (picked) top = std::max(top, 1.5 * std::max(picked->second, picked->first * 0.5));
  const core::EnvelopeCurve curve = core::envelope_curve(envelope, top);
  if (curve.sigma3.size() < 2) {
    ImGui::TextDisabled("the envelope is undefined here");
    return;
  }
  double y0 = curve.sigma1.front(), y1 = curve.sigma1.front();
  for (double v : curve.sigma1)
    if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  if (picked) y0 = std::min(y0, picked->first), y1 = std::max(y1, picked->first);
  y0 = std::min(y0, 0.0);
  if (!(y1 > y0)) y1 = y0 + 1.0;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float width = std::max(200.0f, ImGui::GetContentRegionAvail().x);
  const Frame f = draw_axes(draw, ImVec2(width, width * 0.7f), curve.sigma3.front(), curve.sigma3.back(), y0,
                            y1 * 1.05, "sigma3 (MPa)", "sigma1 (MPa)");
  draw->PushClipRect(f.lo, f.hi, true);
  for (std::size_t i = 1; i < curve.sigma3.size(); ++i)
    if (std::isfinite(curve.sigma1[i - 1]) && std::isfinite(curve.sigma1[i]))
      draw->AddLine(f.at(curve.sigma3[i - 1], curve.sigma1[i - 1]), f.at(curve.sigma3[i], curve.sigma1[i]),
                    IM_COL32(90, 200, 255, 255), 2.0f);
  if (picked) draw->AddCircleFilled(f.at(picked->second, picked->first), 4.0f, IM_COL32(255, 120, 60, 255));
  draw->PopClipRect();
}

void mohr_plot(const FailureEnvelope& envelope, double sigma1, double sigma3) {
  const core::MohrCircles circles = core::mohr_circles(envelope, sigma1, sigma3);
  const double r = std::max({circles.radius, std::isfinite(circles.failure_radius) ? circles.failure_radius : 0.0,
                             1e-6});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float width = std::max(200.0f, ImGui::GetContentRegionAvail().x);
  // Equal scales on both axes so the circles stay round.
  const double span = 2.2 * r, tau_max = 1.15 * r;
  const float pad = ImGui::GetFontSize() * 2.5f;  // draw_axes' margins
  const float height = float((width - pad) * tau_max / (2.0 * span)) + pad + ImGui::GetFontSize();
  const Frame f = draw_axes(draw, ImVec2(width, height), circles.centre - span, circles.centre + span, 0.0, tau_max,
                            "sigma_n (MPa)", "tau (MPa)");
  const float scale = float((f.hi.x - f.lo.x) / (2.0 * span));
  const ImVec2 centre = f.at(circles.centre, 0.0);
  draw->PushClipRect(f.lo, f.hi, true);
  draw->AddCircle(centre, float(circles.radius) * scale, IM_COL32(255, 120, 60, 255), 64, 2.0f);
  if (std::isfinite(circles.failure_radius))
    draw->AddCircle(centre, float(circles.failure_radius) * scale, IM_COL32(90, 200, 255, 255), 64, 1.5f);
  draw->PopClipRect();
  ImGui::TextWrapped("state: centre %.3g, radius %.3g; failure circle radius %.3g", circles.centre, circles.radius,
                      circles.failure_radius);
}

}  // namespace

void draw_criterion_settings(App& app) {
  core::MaterialSpec material = app.document.settings().material;
  const std::vector<core::ComponentEntry> criteria = app.registry.components(Kind::FailureCriterion);
  const core::ComponentEntry* current = nullptr;
  if (material.criterion) {
    try {
      current = &core::find_failure_criterion(app.registry, material.criterion->plugin);
    } catch (const std::exception&) {
    }
  }
  const std::string preview =
      !material.criterion ? "none" : current ? current->name : material.criterion->plugin + " (not loaded)";
  if (ImGui::BeginCombo("criterion", preview.c_str())) {
    if (ImGui::Selectable("none", !material.criterion)) {
      material.criterion.reset();
      app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(material));
      app.undo_stack.break_merge();
    }
    for (const core::ComponentEntry& entry : criteria)
      if (ImGui::Selectable(entry.name.c_str(), current && current->id == entry.id) &&
          !(current && current->id == entry.id)) {
        material.criterion = core::PluginChoice{entry.id, {}};  // the described defaults
        app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(material));
        app.undo_stack.break_merge();
      }
    ImGui::EndCombo();
  }
  if (!material.criterion || !current) return;
  if (auto edit = param_form(current->parameters, material.criterion->parameters)) {
    material.criterion->parameters.set(edit->name, edit->value);
    // Drag frames merge into one SetMaterialCommand until the drag ends.
    app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(material));
    if (edit->finished) app.undo_stack.break_merge();
  }
  const EnvelopeCache& cache = material_envelope(app);
  if (!cache.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.3f, 1.0f), "%s", cache.error.c_str());
}

void draw_envelope_window(App& app) {
  if (!app.document.settings().material.criterion) return;
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const float em = ImGui::GetFontSize();
  // Bottom left of the viewport (layout.cpp's panel sizes), clear of the
  // picked-point window at its top right.
  const float left = std::clamp(screen->WorkSize.x * 0.24f, 240.0f, 360.0f);
  const float bottom = std::clamp(screen->WorkSize.y * 0.2f, 110.0f, 220.0f);
  // Collapsed (its title bar only) until there is a picked state to show,
  // so it does not cover the model; each new pick opens it, upwards from
  // the viewport's bottom edge.
  const auto& hit = app.viewport.picked();
  const std::optional<Vec3> pick = hit ? std::optional<Vec3>(hit->position) : std::nullopt;
  const bool opening = pick && !(app.envelope_pick && *app.envelope_pick == *pick);
  app.envelope_pick = pick;
  // Right of the axis triad, which the engine draws in the viewport's
  // bottom-left corner (clamp(min(w, h) / 4, 90, 150) px square, 8 px in).
  const auto rect = app.viewport.image_rect();
  const float triad = float(std::clamp(int(std::min(rect[2], rect[3])) / 4, 90, 150)) + 16.0f;
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + left + triad,
                                 screen->WorkPos.y + screen->WorkSize.y - bottom - 0.5f * em),
                          opening ? ImGuiCond_Always : ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(20.0f * em, std::min(31.0f * em, screen->WorkSize.y - bottom - em)),
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::SetNextWindowCollapsed(!opening, opening ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Failure envelope", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    const EnvelopeCache& cache = material_envelope(app);
    if (!cache.strength) {
      ImGui::TextWrapped("%s", cache.error.c_str());
    } else {
      const auto picked = picked_principal(app);
      envelope_plot(*cache.strength->envelope, picked);
      if (picked) {
        ImGui::Text("picked: sigma3 %.3g, sigma1 %.3g MPa", picked->second, picked->first);
        mohr_plot(*cache.strength->envelope, picked->first, picked->second);
      } else {
        ImGui::TextWrapped("pick a point after an analysis to see its Mohr circle");
      }
    }
  }
  ImGui::End();
}

}  // namespace adit::gui
