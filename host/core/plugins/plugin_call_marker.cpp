#include "core/plugins/plugin_call_marker.h"

#include <atomic>

namespace adit::core {

namespace {

// One slot per living thread that called a plugin, claimed on its first
// call and given back when the thread ends (the desktop program starts a
// thread per job and per visual layer build, thousands in a long session).
// Threads past the last slot go unmarked (their crashes are reported
// without a name), which keeps the marker free of locks and allocation.
constexpr int kSlots = 256;

struct Slot {
  std::atomic<bool> claimed{false};
  std::atomic<const PluginLink*> link{nullptr};
  std::atomic<const char*> method{nullptr};
};

Slot slots[kSlots];

// The calling thread's slot: a plain int, so the handlers read it without
// the thread-local initialisation a destructor would bring.
thread_local int own_slot = -1;

// Frees the slot when the thread ends; touched only when claiming.
struct SlotRelease {
  bool armed = false;
  ~SlotRelease() {
    if (own_slot < 0 || own_slot >= kSlots) return;
    slots[own_slot].link.store(nullptr, std::memory_order_release);
    slots[own_slot].method.store(nullptr, std::memory_order_relaxed);
    slots[own_slot].claimed.store(false, std::memory_order_release);
    own_slot = -1;
  }
};
thread_local SlotRelease slot_release;

int claim_slot() {
  if (own_slot >= 0) return own_slot;
  slot_release.armed = true;  // first used here, so it runs at this thread's exit
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (slots[i].claimed.compare_exchange_strong(expected, true)) return own_slot = i;
  }
  return own_slot = kSlots;  // none left: this thread stays unmarked
}

}  // namespace

PluginCallMark::PluginCallMark(const PluginLink& link, const char* method) : slot_(claim_slot()) {
  if (slot_ >= kSlots) return;
  Slot& slot = slots[slot_];
  previous_link_ = slot.link.load(std::memory_order_relaxed);
  previous_method_ = slot.method.load(std::memory_order_relaxed);
  // The method first: a reader that sees the link sees its method.
  slot.method.store(method, std::memory_order_relaxed);
  slot.link.store(&link, std::memory_order_release);
}

PluginCallMark::~PluginCallMark() {
  if (slot_ >= kSlots) return;
  Slot& slot = slots[slot_];
  slot.link.store(previous_link_, std::memory_order_release);
  slot.method.store(previous_method_, std::memory_order_relaxed);
}

const PluginLink* plugin_call_in_progress(const char** method) {
  auto read = [&](int i) -> const PluginLink* {
    const PluginLink* link = slots[i].link.load(std::memory_order_acquire);
    if (link && method) *method = slots[i].method.load(std::memory_order_relaxed);
    return link;
  };
  if (own_slot >= 0 && own_slot < kSlots)
    if (const PluginLink* link = read(own_slot)) return link;
  for (int i = 0; i < kSlots; ++i)
    if (const PluginLink* link = read(i)) return link;
  return nullptr;
}

}  // namespace adit::core
