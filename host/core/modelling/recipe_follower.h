// Keeps excavation meshes in step with their recipes. Subscribed to the
// document, it notes which excavations' recipe inputs changed: a polyline
// set a part reads, a part's plugin, parameters or inputs, parts added to or
// removed from an excavation, and the undo / redo of any of these. Then
// rebuild_pending() meshes those excavations with the mesher plugins
// (build_excavation) and writes each mesh with Document::set_data: a derived
// value, not an edit, so it goes through no undo command (undo restores the
// inputs and the mesh follows) and does not mark anything again.
//
// The same work split for a worker thread: take_jobs() on the document's
// thread copies what each build reads, run() needs no document, finish()
// back on the document's thread writes the mesh unless the recipe changed
// again meanwhile (then it is pending once more).
#pragma once

#include "core/document/document.h"
#include "core/mesh/excavation_builder.h"

#include <adit/progress.h>

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace adit::core {

class RecipeFollower {
 public:
  struct Messages {
    std::function<void(const std::string&)> error;  // a recipe that does not build
    std::function<void(const std::string&)> info;   // builds and their notes
  };

  RecipeFollower(Document& document, MesherFactory meshers, Messages messages);
  ~RecipeFollower();
  RecipeFollower(const RecipeFollower&) = delete;
  RecipeFollower& operator=(const RecipeFollower&) = delete;

  bool pending() const { return !dirty_.empty(); }
  const std::set<EntityId>& pending_excavations() const { return dirty_; }

  // One excavation's build, self-contained.
  struct Job {
    EntityId excavation = kNoEntity;
    std::string name;
    Model model;           // the polyline sets its parts read
    ExcavationSpec spec;   // its recipe
    std::uint64_t generation = 0;
  };
  // The pending excavations' jobs; nothing is pending afterwards. Those with
  // nothing to build (no parts, or inputs gone: reported) are settled here.
  std::vector<Job> take_jobs();
  // Thread-safe as long as the meshers are; throws like build_excavation.
  static ExcavationMesh run(const Job& job, const MesherFactory& meshers, Progress& progress);
  // Writes the result; false (nothing written) when the excavation changed
  // or went away since take_jobs.
  bool finish(const Job& job, ExcavationMesh result);
  // The build failed: reported, and the mesh emptied (when still current).
  void fail(const Job& job, const std::string& error);
  // A job that never finished (cancelled): its excavation is pending again.
  void requeue(const Job& job);
  const MesherFactory& meshers() const { return meshers_; }

  // take_jobs, run and finish here and now. A recipe that fails is reported
  // (naming the excavation and part) and its mesh emptied, since it no
  // longer shows the recipe; the rest of the document is untouched.
  // Returns the excavations rebuilt successfully.
  std::vector<EntityId> rebuild_pending(Progress& progress);

  // The document was just filled with meshes already built (a model was
  // opened): nothing is pending.
  void forget_pending();

 private:
  void on_change(const DocumentChange& change);
  void mark(EntityId excavation);
  void mark_readers(EntityId polyline_set);
  void remember_all();
  bool current(const Job& job) const;
  void write_mesh(EntityId excavation, TriangleSurface mesh);

  Document& document_;
  MesherFactory meshers_;
  Messages messages_;
  int token_ = 0;
  bool writing_ = false;
  std::set<EntityId> dirty_;
  std::map<EntityId, std::uint64_t> generation_;  // counts marks, to spot stale jobs
  std::uint64_t next_generation_ = 1;
  // Each part's excavation and the excavations, as last seen: a removed
  // entity is gone from the document when its change arrives.
  std::map<EntityId, EntityId> part_excavation_;
  std::set<EntityId> excavations_;
};

}  // namespace adit::core
