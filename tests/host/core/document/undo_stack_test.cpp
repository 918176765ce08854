// UndoStack semantics (after Qt's QUndoStack), with a minimal command that
// sets a material's E so each state is one number.
#include "core/document/undo_stack.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

class SetE : public UndoCommand {
 public:
  SetE(double value, int merge = -1, std::size_t bytes = 64)
      : value_(value), merge_(merge), bytes_(bytes) {}
  void redo(Document& d) override {
    if (!old_) old_ = d.settings().material.E;
    MaterialSpec m = d.settings().material;
    m.E = value_;
    d.set_material(m);
  }
  void undo(Document& d) override {
    MaterialSpec m = d.settings().material;
    m.E = *old_;
    d.set_material(m);
  }
  std::string text() const override { return "E=" + std::to_string(static_cast<int>(value_)); }
  int merge_id() const override { return merge_; }
  bool merge_with(const UndoCommand& next) override {
    value_ = static_cast<const SetE&>(next).value_;
    return true;
  }
  bool is_obsolete() const override { return old_ && *old_ == value_; }
  std::size_t approximate_bytes() const override { return bytes_; }

 private:
  double value_;
  std::optional<double> old_;
  int merge_;
  std::size_t bytes_;
};

class Failing : public UndoCommand {
 public:
  void redo(Document&) override { throw Error("plugin failed"); }
  void undo(Document&) override {}
  std::string text() const override { return "fail"; }
};

double E(const Document& d) { return d.settings().material.E; }

struct Fixture {
  Document doc;
  UndoStack stack{doc};
  Fixture() {
    MaterialSpec m;
    m.E = 100;
    doc.set_material(m);
  }
};

}  // namespace

TEST_CASE("undo and redo walk the history with texts", "[undo]") {
  Fixture f;
  f.stack.push(std::make_unique<SetE>(200));
  f.stack.push(std::make_unique<SetE>(300));
  CHECK(E(f.doc) == 300);
  CHECK(f.stack.count() == 2);
  CHECK(f.stack.undo_text() == "E=300");
  f.stack.undo();
  CHECK(E(f.doc) == 200);
  CHECK(f.stack.redo_text() == "E=300");
  f.stack.undo();
  CHECK(E(f.doc) == 100);
  CHECK_FALSE(f.stack.can_undo());
  f.stack.undo();  // no-op
  CHECK(E(f.doc) == 100);
  f.stack.redo();
  f.stack.redo();
  CHECK(E(f.doc) == 300);
  CHECK_FALSE(f.stack.can_redo());
  // A push after undo discards the redo steps.
  f.stack.undo();
  f.stack.push(std::make_unique<SetE>(250));
  CHECK(f.stack.count() == 2);
  CHECK_FALSE(f.stack.can_redo());
  CHECK(f.stack.text(1) == "E=250");
}

TEST_CASE("a command that throws is not recorded", "[undo]") {
  Fixture f;
  f.stack.push(std::make_unique<SetE>(200));
  CHECK_THROWS_AS(f.stack.push(std::make_unique<Failing>()), Error);
  CHECK(f.stack.count() == 1);
  CHECK(f.stack.undo_text() == "E=200");
}

TEST_CASE("repeated edits with one merge id are one step", "[undo][merge]") {
  Fixture f;
  for (double v = 101; v <= 150; ++v) f.stack.push(std::make_unique<SetE>(v, 7));  // a drag
  CHECK(f.stack.count() == 1);
  CHECK(E(f.doc) == 150);
  f.stack.undo();
  CHECK(E(f.doc) == 100);
  f.stack.redo();
  CHECK(E(f.doc) == 150);

  // Different merge ids, or none, do not merge.
  f.stack.push(std::make_unique<SetE>(160, 8));
  f.stack.push(std::make_unique<SetE>(170));
  f.stack.push(std::make_unique<SetE>(180));
  CHECK(f.stack.count() == 4);

  // break_merge ends a drag: the next one is its own step.
  f.stack.push(std::make_unique<SetE>(190, 7));
  f.stack.break_merge();
  f.stack.push(std::make_unique<SetE>(195, 7));
  CHECK(f.stack.count() == 6);
}

TEST_CASE("a drag back to the start leaves no step", "[undo][merge]") {
  Fixture f;
  f.stack.push(std::make_unique<SetE>(120, 7));
  f.stack.push(std::make_unique<SetE>(100, 7));
  CHECK(f.stack.count() == 0);
  CHECK(E(f.doc) == 100);
  f.stack.push(std::make_unique<SetE>(100));  // a no-op push records nothing
  CHECK(f.stack.count() == 0);
}

TEST_CASE("macros group commands into one step", "[undo][macro]") {
  Fixture f;
  f.stack.begin_macro("Three edits");
  f.stack.push(std::make_unique<SetE>(200));
  f.stack.begin_macro("inner");
  f.stack.push(std::make_unique<SetE>(300));
  f.stack.end_macro();
  f.stack.push(std::make_unique<SetE>(400));
  CHECK(f.stack.in_macro());
  CHECK_FALSE(f.stack.can_undo());
  CHECK(f.stack.dirty());
  f.stack.end_macro();
  CHECK(f.stack.count() == 1);
  CHECK(f.stack.undo_text() == "Three edits");
  CHECK(E(f.doc) == 400);
  f.stack.undo();
  CHECK(E(f.doc) == 100);
  f.stack.redo();
  CHECK(E(f.doc) == 400);
  // An empty macro makes no step.
  f.stack.begin_macro("nothing");
  f.stack.end_macro();
  CHECK(f.stack.count() == 1);
  f.stack.end_macro();  // unbalanced: ignored
  CHECK(f.stack.count() == 1);
}

TEST_CASE("clean index follows save, undo and redo", "[undo][clean]") {
  Fixture f;
  CHECK(f.stack.is_clean());
  int notified = 0;
  f.stack.subscribe([&] { ++notified; });
  f.stack.push(std::make_unique<SetE>(200));
  CHECK(f.stack.dirty());
  f.stack.set_clean();  // saved at E=200
  CHECK(f.stack.is_clean());
  CHECK(f.stack.clean_index() == 1);
  f.stack.push(std::make_unique<SetE>(300));
  CHECK(f.stack.dirty());
  f.stack.undo();
  CHECK(f.stack.is_clean());
  f.stack.undo();
  CHECK(f.stack.dirty());
  f.stack.redo();
  CHECK(f.stack.is_clean());
  CHECK(notified >= 6);

  // Merging never swallows the saved state.
  f.stack.push(std::make_unique<SetE>(210, 7));
  f.stack.set_clean();
  f.stack.push(std::make_unique<SetE>(220, 7));
  CHECK(f.stack.dirty());
  f.stack.undo();
  CHECK(f.stack.is_clean());
  CHECK(E(f.doc) == 210);

  // Branching off below the saved state makes it unreachable.
  f.stack.undo();
  f.stack.push(std::make_unique<SetE>(999));
  CHECK(f.stack.clean_index() == -1);
  CHECK(f.stack.dirty());
  f.stack.clear();
  CHECK(f.stack.is_clean());
  CHECK(f.stack.count() == 0);
}

TEST_CASE("step limit drops the oldest steps", "[undo][limit]") {
  Fixture f;
  f.stack.set_step_limit(3);
  for (double v = 1; v <= 5; ++v) f.stack.push(std::make_unique<SetE>(v * 1000));
  CHECK(f.stack.count() == 3);
  CHECK(f.stack.text(0) == "E=3000");
  while (f.stack.can_undo()) f.stack.undo();
  CHECK(E(f.doc) == 2000);  // the state before the oldest kept step
  f.stack.set_clean();
  f.stack.redo();
  f.stack.push(std::make_unique<SetE>(7000));
  f.stack.push(std::make_unique<SetE>(8000));
  f.stack.push(std::make_unique<SetE>(9000));
  CHECK(f.stack.count() == 3);
  CHECK(f.stack.clean_index() == -1);  // the saved step was dropped
}

TEST_CASE("memory limit drops the oldest steps but keeps the newest", "[undo][limit]") {
  Fixture f;
  f.stack.set_memory_limit(1000);
  for (double v = 1; v <= 10; ++v) f.stack.push(std::make_unique<SetE>(v, -1, 300));
  CHECK(f.stack.count() == 3);
  CHECK(f.stack.memory_bytes() == 900);
  f.stack.push(std::make_unique<SetE>(11, -1, 5000));  // alone over the limit
  CHECK(f.stack.count() == 1);
  f.stack.undo();
  CHECK(E(f.doc) == 10);
}
