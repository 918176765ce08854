#include "core/modelling/recipe_follower.h"

#include <adit/error.h>


namespace adit::core {
namespace {

// Polyline sets are named by id in the model given to the builder, so two
// sets sharing a name cannot be confused.
std::string set_key(EntityId id) { return "#" + std::to_string(id); }

// The model of one excavation's recipe: the same conversion as
// model_from_document, limited to what this excavation reads, so a broken
// recipe elsewhere does not stop it.
Model recipe_model(const Document& document, const Entity& excavation, ExcavationSpec& spec) {
  Model model;
  model.units = document.settings().units;
  model.axes = document.settings().axes;
  spec.name = excavation.name;
  const auto& data = std::get<ExcavationData>(excavation.data);
  std::set<EntityId> sets;
  for (std::size_t k = 0; k < data.parts.size(); ++k) {
    const Entity* entity = document.find(data.parts[k]);
    const auto* part = entity ? std::get_if<SurfacePartData>(&entity->data) : nullptr;
    if (!part) continue;  // a dangling part id: nothing to mesh
    RecipePart recipe{entity->name, part->plugin, part->parameters, {}};
    for (const PartInputRef& ref : part->inputs) {
      PartInput input;
      if (ref.boundary_of != kNoEntity) {
        // By the part's current name; the builder finds it among the parts
        // before this one (and says so when it is not there).
        const Entity* source = document.find(ref.boundary_of);
        if (!source || source->kind() != EntityKind::SurfacePart)
          throw Error("excavation '" + excavation.name + "' part " + std::to_string(k + 1) + " '" + entity->name +
                      "' (" + part->plugin + "): the part #" + std::to_string(ref.boundary_of) +
                      " whose boundary it closes no longer exists");
        input.boundary_of = BoundaryRef{source->name, ref.end};
      } else if (ref.polyline) {
        input.polyline = ref.polyline;
      } else {
        const Entity* set = document.find(ref.polyline_set);
        if (!set || set->kind() != EntityKind::PolylineSet)
          throw Error("excavation '" + excavation.name + "' part " + std::to_string(k + 1) + " '" + entity->name +
                      "' (" + part->plugin + "): its input polyline set #" + std::to_string(ref.polyline_set) +
                      " no longer exists");
        input.polyline_set = set_key(ref.polyline_set);
        if (sets.insert(ref.polyline_set).second)
          model.polyline_sets.push_back({input.polyline_set, std::get<PolylineSetData>(set->data).polylines});
      }
      recipe.inputs.push_back(std::move(input));
    }
    spec.recipe.push_back(std::move(recipe));
  }
  return model;
}

}  // namespace

RecipeFollower::RecipeFollower(Document& document, MesherFactory meshers, Messages messages)
    : document_(document), meshers_(std::move(meshers)), messages_(std::move(messages)) {
  remember_all();
  token_ = document_.subscribe([this](const DocumentChange& change) { on_change(change); });
}

RecipeFollower::~RecipeFollower() { document_.unsubscribe(token_); }

void RecipeFollower::remember_all() {
  part_excavation_.clear();
  excavations_.clear();
  for (EntityId id : document_.ids()) {
    const EntityData& data = document_.at(id).data;
    if (const auto* part = std::get_if<SurfacePartData>(&data)) part_excavation_[id] = part->excavation;
    if (std::holds_alternative<ExcavationData>(data)) excavations_.insert(id);
  }
}

void RecipeFollower::forget_pending() {
  dirty_.clear();
  generation_.clear();  // jobs still running are stale
  remember_all();
}

void RecipeFollower::mark(EntityId excavation) {
  if (excavation == kNoEntity) return;
  dirty_.insert(excavation);
  generation_[excavation] = next_generation_++;
}

void RecipeFollower::mark_readers(EntityId polyline_set) {
  for (EntityId part : document_.parts_depending_on(polyline_set)) {
    auto it = part_excavation_.find(part);
    if (it != part_excavation_.end()) mark(it->second);
  }
}

void RecipeFollower::on_change(const DocumentChange& change) {
  using Kind = DocumentChange::Kind;
  if (writing_ || change.kind == Kind::Renamed || change.kind == Kind::SettingsChanged) return;
  if (change.kind == Kind::Reset) {
    forget_pending();
    return;
  }
  if (change.kind == Kind::Removed) {
    if (auto it = part_excavation_.find(change.id); it != part_excavation_.end()) {
      mark(it->second);
      part_excavation_.erase(it);
    } else if (excavations_.erase(change.id)) {
      dirty_.erase(change.id);
      generation_.erase(change.id);
    } else {
      mark_readers(change.id);  // a polyline set (its readers still name it)
    }
    return;
  }
  const Entity* entity = document_.find(change.id);
  if (!entity) return;
  if (const auto* part = std::get_if<SurfacePartData>(&entity->data)) {
    auto it = part_excavation_.find(change.id);
    if (it != part_excavation_.end() && it->second != part->excavation) mark(it->second);
    part_excavation_[change.id] = part->excavation;
    mark(part->excavation);
  } else if (std::get_if<PolylineSetData>(&entity->data)) {
    mark_readers(change.id);
  } else if (const auto* excavation = std::get_if<ExcavationData>(&entity->data)) {
    // An edit of the excavation itself (not the mesh this class wrote):
    // its parts, or an undo that put back an older mesh.
    excavations_.insert(change.id);
    if (!excavation->parts.empty() || !excavation->mesh.triangles.empty()) mark(change.id);
  }
}

std::vector<RecipeFollower::Job> RecipeFollower::take_jobs() {
  std::vector<Job> jobs;
  const std::set<EntityId> todo = std::move(dirty_);
  dirty_.clear();
  for (EntityId id : todo) {
    const Entity* entity = document_.find(id);
    const auto* data = entity ? std::get_if<ExcavationData>(&entity->data) : nullptr;
    if (!data || !data->surface_file.empty()) continue;  // gone, or read from a file
    if (data->parts.empty()) {
      if (!data->mesh.triangles.empty()) write_mesh(id, {});
      continue;
    }
    Job job;
    job.excavation = id;
    job.name = entity->name;
    job.generation = generation_[id];
    try {
      job.model = recipe_model(document_, *entity, job.spec);
    } catch (const std::exception& e) {
      fail(job, e.what());
      continue;
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

ExcavationMesh RecipeFollower::run(const Job& job, const MesherFactory& meshers, Progress& progress) {
  return build_excavation(job.model, job.spec, meshers, progress);
}

bool RecipeFollower::current(const Job& job) const {
  const Entity* entity = document_.find(job.excavation);
  auto it = generation_.find(job.excavation);
  return entity && entity->kind() == EntityKind::Excavation && it != generation_.end() &&
         it->second == job.generation;
}

bool RecipeFollower::finish(const Job& job, ExcavationMesh result) {
  if (!current(job)) return false;
  if (messages_.info) {
    messages_.info("rebuilt excavation '" + job.name + "': " + std::to_string(result.surface.triangles.size()) +
                   " triangles");
    for (const std::string& note : result.notes) messages_.info("excavation '" + job.name + "': " + note);
  }
  write_mesh(job.excavation, std::move(result.surface));
  return true;
}

void RecipeFollower::fail(const Job& job, const std::string& error) {
  if (!current(job)) return;
  if (messages_.error) messages_.error("cannot rebuild: " + error);
  write_mesh(job.excavation, {});
}

void RecipeFollower::requeue(const Job& job) {
  if (current(job)) dirty_.insert(job.excavation);
}

std::vector<EntityId> RecipeFollower::rebuild_pending(Progress& progress) {
  std::vector<EntityId> built;
  std::vector<Job> jobs = take_jobs();
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    try {
      if (finish(jobs[i], run(jobs[i], meshers_, progress))) built.push_back(jobs[i].excavation);
    } catch (const Cancelled&) {
      for (std::size_t j = i; j < jobs.size(); ++j) requeue(jobs[j]);  // still out of date
      throw;
    } catch (const std::exception& e) {
      fail(jobs[i], e.what());
    }
  }
  return built;
}

void RecipeFollower::write_mesh(EntityId id, TriangleSurface mesh) {
  EntityData data = document_.at(id).data;
  std::get<ExcavationData>(data).mesh = std::move(mesh);
  writing_ = true;
  try {
    document_.set_data(id, std::move(data));
  } catch (...) {
    writing_ = false;
    throw;
  }
  writing_ = false;
}

}  // namespace adit::core
