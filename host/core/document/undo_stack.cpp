#include "core/document/undo_stack.h"

namespace adit::core {

// Commands grouped between begin_macro and end_macro: one undo step.
class UndoStack::Macro : public UndoCommand {
 public:
  explicit Macro(std::string text) : text_(std::move(text)) {}
  void redo(Document& document) override {
    for (auto& child : children_) child->redo(document);
  }
  void undo(Document& document) override {
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) (*it)->undo(document);
  }
  std::string text() const override { return text_; }
  std::size_t approximate_bytes() const override {
    std::size_t n = sizeof(*this) + text_.size();
    for (const auto& child : children_) n += child->approximate_bytes();
    return n;
  }
  // Adds an executed command, merging it into the last child when allowed.
  void add(std::unique_ptr<UndoCommand> command) {
    if (!children_.empty()) {
      UndoCommand& last = *children_.back();
      if (last.merge_id() >= 0 && last.merge_id() == command->merge_id() &&
          last.merge_with(*command)) {
        if (last.is_obsolete()) children_.pop_back();
        return;
      }
    }
    children_.push_back(std::move(command));
  }
  bool empty() const { return children_.empty(); }

 private:
  std::string text_;
  std::vector<std::unique_ptr<UndoCommand>> children_;
};

UndoStack::UndoStack(Document& document) : document_(document) {}
UndoStack::~UndoStack() = default;

void UndoStack::push(std::unique_ptr<UndoCommand> command) {
  if (!command) return;
  command->redo(document_);  // throws: nothing recorded
  const bool broken = merge_broken_;
  merge_broken_ = false;
  if (command->is_obsolete()) return;  // changed nothing
  if (in_macro()) {
    open_macros_.back()->add(std::move(command));
    return;
  }
  // Qt's rule: never merge into the saved state, so is_clean() stays honest.
  if (!broken && index_ > 0 && index_ == count() && index_ != clean_index_) {
    UndoCommand& top = *steps_[static_cast<std::size_t>(index_ - 1)];
    if (top.merge_id() >= 0 && top.merge_id() == command->merge_id() && top.merge_with(*command)) {
      if (top.is_obsolete()) {
        steps_.pop_back();
        --index_;
      }
      enforce_limits();
      notify();
      return;
    }
  }
  record(std::move(command));
}

void UndoStack::record(std::unique_ptr<UndoCommand> command) {
  if (index_ < count()) {
    steps_.erase(steps_.begin() + index_, steps_.end());
    if (clean_index_ > index_) clean_index_ = -1;  // the saved state can't be redone to
  }
  steps_.push_back(std::move(command));
  ++index_;
  enforce_limits();
  notify();
}

bool UndoStack::can_undo() const { return !in_macro() && index_ > 0; }
bool UndoStack::can_redo() const { return !in_macro() && index_ < count(); }

void UndoStack::undo() {
  if (!can_undo()) return;
  steps_[static_cast<std::size_t>(index_ - 1)]->undo(document_);
  --index_;
  merge_broken_ = false;
  notify();
}

void UndoStack::redo() {
  if (!can_redo()) return;
  steps_[static_cast<std::size_t>(index_)]->redo(document_);
  ++index_;
  notify();
}

std::string UndoStack::undo_text() const {
  return can_undo() ? steps_[static_cast<std::size_t>(index_ - 1)]->text() : std::string();
}

std::string UndoStack::redo_text() const {
  return can_redo() ? steps_[static_cast<std::size_t>(index_)]->text() : std::string();
}

std::string UndoStack::text(int step) const {
  if (step < 0 || step >= count()) return {};
  return steps_[static_cast<std::size_t>(step)]->text();
}

void UndoStack::begin_macro(const std::string& text) {
  open_macros_.push_back(std::make_unique<Macro>(text));
  if (open_macros_.size() == 1) notify();  // dirty while a macro is open
}

void UndoStack::end_macro() {
  if (open_macros_.empty()) return;
  std::unique_ptr<Macro> macro = std::move(open_macros_.back());
  open_macros_.pop_back();
  if (macro->empty()) {
    if (open_macros_.empty()) notify();
    return;
  }
  if (!open_macros_.empty())
    open_macros_.back()->add(std::move(macro));
  else
    record(std::move(macro));
}

void UndoStack::set_clean() {
  clean_index_ = index_;
  notify();
}

void UndoStack::set_step_limit(int steps) {
  step_limit_ = steps < 0 ? 0 : steps;
  enforce_limits();
  notify();
}

void UndoStack::set_memory_limit(std::size_t bytes) {
  memory_limit_ = bytes;
  enforce_limits();
  notify();
}

std::size_t UndoStack::memory_bytes() const {
  std::size_t n = 0;
  for (const auto& step : steps_) n += step->approximate_bytes();
  return n;
}

void UndoStack::enforce_limits() {
  auto over = [&] {
    if (count() <= 1) return false;
    if (step_limit_ > 0 && count() > step_limit_) return true;
    return memory_limit_ > 0 && memory_bytes() > memory_limit_;
  };
  while (over()) {
    if (index_ > 0) {  // forget the oldest undoable step
      steps_.erase(steps_.begin());
      --index_;
      clean_index_ = clean_index_ > 0 ? clean_index_ - 1 : -1;
    } else {  // nothing to undo: forget the farthest redo step
      steps_.pop_back();
      if (clean_index_ > count()) clean_index_ = -1;
    }
  }
}

void UndoStack::clear() {
  steps_.clear();
  open_macros_.clear();
  index_ = 0;
  clean_index_ = 0;
  merge_broken_ = false;
  notify();
}

int UndoStack::subscribe(std::function<void()> observer) {
  const int token = next_token_++;
  observers_.emplace(token, std::move(observer));
  return token;
}

void UndoStack::unsubscribe(int token) { observers_.erase(token); }

void UndoStack::notify() {
  const auto observers = observers_;
  for (const auto& [token, observer] : observers) observer();
}

}  // namespace adit::core
