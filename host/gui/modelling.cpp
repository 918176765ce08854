#include "gui/modelling.h"

#include "core/modelling/polyline_commands.h"
#include "core/modelling/polyline_edits.h"
#include "gui/log.h"
#include "gui/worker.h"

#include <adit/error.h>
#include <adit/mesher.h>

#include <optional>

namespace adit::gui {

Modelling::Modelling(core::Document& document, core::UndoStack& stack, const core::PluginRegistry& registry,
                     Log& log)
    : document_(document), stack_(stack), registry_(registry), log_(log) {
  const core::MesherFactory meshers = [&registry](const std::string& id) -> std::shared_ptr<const Mesher> {
    return registry.create<Mesher>(id);
  };
  core::RecipeFollower::Messages messages;
  messages.error = [&log](const std::string& m) { log.error(m); };
  messages.info = [&log](const std::string& m) { log.info(m); };
  follower_ = std::make_unique<core::RecipeFollower>(document, meshers, std::move(messages));
}

core::EntityId Modelling::add_typed_polyline() {
  typed.error.clear();
  try {
    Polyline polyline = core::parse_polyline(typed.text, typed.closed, typed.name);
    if (typed.into != core::kNoEntity) {
      core::add_polyline(stack_, document_, typed.into, std::move(polyline));
      return typed.into;
    }
    return core::add_polyline_set(stack_, document_, typed.name.empty() ? "polyline" : typed.name,
                                  std::move(polyline));
  } catch (const std::exception& e) {
    typed.error = e.what();
    return core::kNoEntity;
  }
}

void Modelling::open_recipe_form(const std::string& plugin, core::EntityId selected) {
  form = RecipeForm{};
  form.open = true;
  form.plugin = plugin;
  if (const core::Entity* entity = document_.find(selected)) {
    if (entity->kind() == core::EntityKind::PolylineSet) form.inputs.push_back(selected);
    if (const auto* part = std::get_if<core::SurfacePartData>(&entity->data)) form.excavation = part->excavation;
    if (const auto* excavation = std::get_if<core::ExcavationData>(&entity->data))
      if (excavation->surface_file.empty()) form.excavation = selected;
  }
  form.new_excavation = document_.unique_name(core::EntityKind::Excavation, "excavation");
}

core::CreatedPart Modelling::create_part() {
  form.error.clear();
  try {
    const core::ComponentEntry* entry = registry_.find(form.plugin);
    if (!entry || entry->kind != Kind::Mesher) throw Error("the mesher '" + form.plugin + "' is not loaded");
    core::PartRecipe recipe;
    recipe.plugin = form.plugin;
    recipe.parameter_descs = entry->parameters;
    recipe.overrides = form.values;
    recipe.inputs = form.inputs;
    recipe.excavation = form.excavation;
    recipe.new_excavation = form.new_excavation.empty() ? "excavation" : form.new_excavation;
    recipe.close_ends = form.close_ends && can_close_ends();
    const core::CreatedPart created = core::add_recipe_part(stack_, document_, recipe);
    log_.info(core::recipe_verb(form.plugin) + ": part '" + document_.at(created.part).name + "' in excavation '" +
              document_.at(created.excavation).name + "'");
    return created;
  } catch (const std::exception& e) {
    form.error = e.what();
    return {};
  }
}

bool Modelling::can_close_ends() const {
  // One contour, extruded along its normal or along a path (second input).
  if (form.plugin != "adit.mesher.extrusion" || form.inputs.empty() || form.inputs.size() > 2) return false;
  const core::Entity* set = document_.find(form.inputs[0]);
  const auto* data = set ? std::get_if<core::PolylineSetData>(&set->data) : nullptr;
  return data && data->polylines.size() == 1 && data->polylines[0].closed;
}

void Modelling::rebuild_meshes(Worker& worker) {
  const bool held = held_ || tool.dragging();
  held_ = false;
  if (worker.busy()) return;
  if (running_) {  // the last rebuild was cancelled: still to do
    for (const core::RecipeFollower::Job& job : *running_) follower_->requeue(job);
    running_.reset();
  }
  if (held || !follower_->pending()) return;
  auto jobs = std::make_shared<std::vector<core::RecipeFollower::Job>>(follower_->take_jobs());
  if (jobs->empty()) return;
  // Each job's mesh or error, filled on the worker thread.
  struct Outcome {
    std::optional<core::ExcavationMesh> mesh;
    std::string error;
  };
  auto outcomes = std::make_shared<std::vector<Outcome>>(jobs->size());
  const core::MesherFactory meshers = follower_->meshers();
  running_ = jobs;
  const bool started = worker.start(
      jobs->size() == 1 ? "Rebuild " + jobs->front().name : "Rebuild meshes",
      [jobs, outcomes, meshers](Progress& progress) {
        for (std::size_t i = 0; i < jobs->size(); ++i) {
          try {
            (*outcomes)[i].mesh = core::RecipeFollower::run((*jobs)[i], meshers, progress);
          } catch (const Cancelled&) {
            throw;
          } catch (const std::exception& e) {
            (*outcomes)[i].error = e.what();
          }
        }
      },
      [this, jobs, outcomes] {
        running_.reset();
        for (std::size_t i = 0; i < jobs->size(); ++i) {
          if ((*outcomes)[i].mesh)
            follower_->finish((*jobs)[i], std::move(*(*outcomes)[i].mesh));
          else
            follower_->fail((*jobs)[i], (*outcomes)[i].error);
        }
      });
  if (!started) {
    for (const core::RecipeFollower::Job& job : *jobs) follower_->requeue(job);
    running_.reset();
  }
}

}  // namespace adit::gui
