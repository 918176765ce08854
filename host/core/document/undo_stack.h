// An undo stack with Qt QUndoStack semantics: push() runs a command and
// records it; undo / redo with a text; merging of repeated edits with the
// same merge id (a slider drag is one step); macros that group commands into
// one step; a clean index marking the saved state; limits on steps and on
// (approximate) memory. Commands hold host-side data only, never plugin
// objects, so they outlive any plugin.
#pragma once

#include "core/document/document.h"

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace adit::core {

class UndoCommand {
 public:
  virtual ~UndoCommand() = default;
  virtual void redo(Document& document) = 0;
  virtual void undo(Document& document) = 0;
  virtual std::string text() const = 0;
  // Commands with the same id >= 0 may merge (see merge_with).
  virtual int merge_id() const { return -1; }
  // Absorb `next` (pushed and already executed) into this; true on success.
  virtual bool merge_with(const UndoCommand& next) {
    (void)next;
    return false;
  }
  // A merged command that changes nothing any more is dropped.
  virtual bool is_obsolete() const { return false; }
  virtual std::size_t approximate_bytes() const { return sizeof(*this); }
};

class UndoStack {
 public:
  explicit UndoStack(Document& document);
  ~UndoStack();
  UndoStack(const UndoStack&) = delete;
  UndoStack& operator=(const UndoStack&) = delete;

  // Runs command->redo(document), then records it (discarding redoable
  // steps), merging with the top step when allowed. Inside a macro the
  // command joins the macro. When redo throws, nothing is recorded.
  void push(std::unique_ptr<UndoCommand> command);

  bool can_undo() const;
  bool can_redo() const;
  void undo();  // no-op when !can_undo() or inside a macro
  void redo();
  std::string undo_text() const;  // "" when nothing to undo
  std::string redo_text() const;

  // Group the commands pushed until end_macro into one step named text.
  // Macros nest; only the outermost makes a step. An empty macro makes none.
  void begin_macro(const std::string& text);
  void end_macro();
  bool in_macro() const { return !open_macros_.empty(); }

  // Next push does not merge with the current top (e.g. a drag ended).
  void break_merge() { merge_broken_ = true; }

  int count() const { return static_cast<int>(steps_.size()); }
  int index() const { return index_; }  // steps done: 0..count()
  std::string text(int step) const;

  // Clean state: where the document was last saved. -1 when unreachable
  // (the saved step was discarded).
  void set_clean();
  bool is_clean() const { return clean_index_ == index_ && !in_macro(); }
  bool dirty() const { return !is_clean(); }
  int clean_index() const { return clean_index_; }

  // Oldest steps are dropped beyond these (0 = unlimited). The newest step
  // is always kept.
  void set_step_limit(int steps);
  void set_memory_limit(std::size_t bytes);
  std::size_t memory_bytes() const;

  void clear();  // forget every step; the current state becomes clean

  // Called after every change of index, count or clean state (title star).
  int subscribe(std::function<void()> observer);
  void unsubscribe(int token);

 private:
  class Macro;
  void record(std::unique_ptr<UndoCommand> command);
  void enforce_limits();
  void notify();

  Document& document_;
  std::vector<std::unique_ptr<UndoCommand>> steps_;
  int index_ = 0;
  int clean_index_ = 0;
  std::vector<std::unique_ptr<Macro>> open_macros_;
  bool merge_broken_ = false;
  int step_limit_ = 0;
  std::size_t memory_limit_ = 0;
  std::map<int, std::function<void()>> observers_;
  int next_token_ = 1;
};

}  // namespace adit::core
