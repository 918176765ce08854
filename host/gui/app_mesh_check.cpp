// The App's mesh-check actions: Geometry > Check meshes on the worker, the
// defect rows and their highlights, framing one defect in the viewport,
// Reorient normals as one undo step, and marking results stale.
#include "gui/app.h"

#include "core/document/commands.h"
#include "core/surface_writers/surface_writers.h"
#include "render/check_highlights.h"

#include <adit/error.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>

namespace adit::gui {
namespace {

std::string counted(std::size_t n, const std::string& what) { return std::to_string(n) + " " + what; }

// Every excavation's assembled mesh; while one has none, its parts' surfaces.
void gather(const core::Document& document, std::vector<TriangleSurface>& surfaces,
            std::vector<CheckedSurface>& sources) {
  for (core::EntityId id : document.ids(core::EntityKind::Excavation)) {
    const core::Entity& entity = document.at(id);
    const auto& excavation = std::get<core::ExcavationData>(entity.data);
    if (!excavation.mesh.triangles.empty()) {
      surfaces.push_back(excavation.mesh);
      surfaces.back().name = entity.name;
      sources.push_back({id, core::kNoEntity, !excavation.surface_file.empty()});
      continue;
    }
    for (core::EntityId part_id : excavation.parts) {
      const core::Entity* part = document.find(part_id);
      const auto* data = part ? std::get_if<core::SurfacePartData>(&part->data) : nullptr;
      if (!data || data->surface.triangles.empty()) continue;
      surfaces.push_back(data->surface);
      surfaces.back().name = entity.name + " / " + part->name;
      sources.push_back({id, part_id, false});
    }
  }
}

std::string summary(const core::MeshCheckReport& report, const core::DefectList& defects) {
  char stats[96];
  std::snprintf(stats, sizeof stats, "max aspect ratio %.3g, min angle %.3g deg", report.max_aspect_ratio,
                report.min_angle_deg);
  const std::string size = counted(report.surface_count, report.surface_count == 1 ? "surface, " : "surfaces, ") +
                           counted(report.triangle_count, "triangles");
  if (report.valid()) return "mesh check: valid (" + size + "; " + stats + ")";
  std::string found;
  for (const core::DefectGroup& g : defects.groups) {
    found += (found.empty() ? "" : ", ") + counted(g.count, core::defect_kind_name(g.kind));
    if (g.kind == core::DefectKind::OpenEdge) found += " of " + counted(report.open_edge_count, "open edges");
  }
  return "mesh check: " + found + " (" + size + "; " + stats + ")";
}

// Beside the original: "drift.obj" -> "drift-reoriented.obj" (OBJ when the
// original's format cannot be written).
std::string reoriented_path(const std::string& original) {
  const std::filesystem::path p(original);
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".obj" && ext != ".stl" && ext != ".off") ext = ".obj";
  std::string stem = p.stem().string();
  const std::string suffix = "-reoriented";
  if (stem.size() < suffix.size() || stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) != 0)
    stem += suffix;
  return (p.parent_path() / (stem + ext)).string();
}

}  // namespace

void App::on_mesh_check_change(const core::DocumentChange& change) {
  using Kind = core::DocumentChange::Kind;
  if (change.kind == Kind::Reset) {
    // Another document: its meshes were never checked.
    ++mesh_check_resets_;
    const bool open = mesh_check.panel_open;
    mesh_check = MeshCheckState{};
    mesh_check.panel_open = open;
    viewport.set_extra_layers({});
    return;
  }
  if (change.kind == Kind::SettingsChanged) return;
  const core::Entity* entity = document.find(change.id);
  const bool geometry = entity ? entity->kind() == core::EntityKind::Excavation ||
                                     entity->kind() == core::EntityKind::SurfacePart
                               : std::any_of(mesh_check.sources.begin(), mesh_check.sources.end(),
                                             [&](const CheckedSurface& s) {
                                               return s.excavation == change.id || s.part == change.id;
                                             });
  if (!geometry || change.kind == Kind::Renamed) return;
  ++mesh_check_edits_;
  if (mesh_check.ran) mesh_check.stale = true;
}

void App::run_mesh_check() {
  if (worker.busy()) {
    log.warning("busy: wait for '" + worker.label() + "' or cancel it");
    return;
  }
  auto surfaces = std::make_shared<std::vector<TriangleSurface>>();
  std::vector<CheckedSurface> sources;
  gather(document, *surfaces, sources);
  if (surfaces->empty()) {
    log.warning("mesh check: the document has no excavation mesh (import a surface or build one from polylines)");
    return;
  }
  auto report = std::make_shared<core::MeshCheckReport>();
  auto defects = std::make_shared<core::DefectList>();
  const int edits = mesh_check_edits_, resets = mesh_check_resets_;
  worker.start(
      "Check meshes",
      [surfaces, report, defects](Progress& progress) {
        *report = core::check_mesh(*surfaces, {}, progress);  // Cancel stops it inside
        progress.report(0.9, "listing defects");
        *defects = core::defect_list(*report, *surfaces);
        progress.report(1.0, "done");
      },
      [this, surfaces, sources, report, defects, edits, resets] {
        if (resets != mesh_check_resets_) return;  // another document since
        mesh_check.ran = true;
        mesh_check.stale = edits != mesh_check_edits_;
        mesh_check.panel_open = true;
        mesh_check.surfaces = std::move(*surfaces);
        mesh_check.sources = sources;
        mesh_check.report = std::move(*report);
        mesh_check.defects = std::move(*defects);
        mesh_check.selected.reset();
        show_mesh_check_highlights();
        const std::string line = summary(mesh_check.report, mesh_check.defects);
        if (mesh_check.report.valid())
          log.info(line);
        else
          log.warning(line);
      });
}

void App::show_mesh_check_highlights() {
  if (!mesh_check.ran) {
    viewport.set_extra_layers({});
    return;
  }
  viewport.set_extra_layers(
      render::check_highlight_layers(mesh_check.defects, mesh_check.surfaces, mesh_check.selected));
}

void App::select_defect(std::size_t row) {
  if (row >= mesh_check.defects.rows.size()) return;
  mesh_check.selected = row;
  mesh_check.scroll_to_selected = true;
  show_mesh_check_highlights();
  const core::Defect& defect = mesh_check.defects.rows[row];
  viewport.focus(defect.location, defect.radius);
}

void App::clear_mesh_check() {
  const bool open = mesh_check.panel_open;
  mesh_check = MeshCheckState{};
  mesh_check.panel_open = open;
  show_mesh_check_highlights();
}

std::size_t App::reorient_normals() {
  if (worker.busy()) {
    log.warning("busy: wait for '" + worker.label() + "' or cancel it");
    return 0;
  }
  // The excavations the last check found misoriented or inconsistently
  // wound; without a check, every excavation with a mesh.
  std::set<core::EntityId> targets;
  auto add = [&](std::uint32_t surface) {
    if (surface < mesh_check.sources.size() && mesh_check.sources[surface].part == core::kNoEntity)
      targets.insert(mesh_check.sources[surface].excavation);
  };
  if (mesh_check.ran) {
    for (std::uint32_t s : mesh_check.report.misoriented_surfaces) add(s);
    for (const core::MeshEdge& e : mesh_check.report.inconsistent_edges) add(e.surface);
  } else {
    for (core::EntityId id : document.ids(core::EntityKind::Excavation)) targets.insert(id);
  }
  std::size_t total = 0;
  undo_stack.begin_macro("Reorient normals");
  for (core::EntityId id : targets) {
    const core::Entity* entity = document.find(id);
    if (!entity) continue;
    core::ExcavationData data = std::get<core::ExcavationData>(entity->data);
    if (data.mesh.triangles.empty()) continue;
    std::vector<TriangleSurface> one{data.mesh};
    const std::size_t flipped = core::orient_into_rock(one);
    if (flipped == 0) continue;
    data.mesh = std::move(one.front());
    const std::string name = "'" + entity->name + "'";
    std::string note;
    if (!data.surface_file.empty()) {
      // The model refers to the file, so the fix has to live in a file.
      const std::string original = data.surface_file, written = reoriented_path(original);
      try {
        core::write_surface_file(written, {data.mesh});
      } catch (const std::exception& e) {
        log.error("cannot reorient " + name + ": " + e.what());
        continue;
      }
      data.surface_file = written;
      data.importer.clear();
      note = "wrote " + written + ", which the excavation now reads (undo goes back to " + original + ")";
    } else if (!data.parts.empty()) {
      note = "it is built from its recipe, so this fixes the document's mesh only: the builder orients a "
             "rebuilt mesh into the rock itself, and saved models keep the recipe, not this mesh";
    } else {
      note = "it has no surface file or recipe, so the fix is in this session's mesh only";
    }
    undo_stack.push(std::make_unique<core::SetEntityDataCommand>(id, std::move(data),
                                                                 "Reorient normals of " + name));
    log.info("reoriented " + std::to_string(flipped) + " triangles of " + name + ": " + note);
    total += flipped;
  }
  undo_stack.end_macro();
  if (total == 0) {
    log.info("reorient normals: every checked surface already points into the rock");
    return 0;
  }
  if (mesh_check.ran) run_mesh_check();  // show the result of the fix
  return total;
}

}  // namespace adit::gui
