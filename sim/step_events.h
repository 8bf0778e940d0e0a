// StepEvents: what the sensors emitted during one simulation step, as an ordered list of typed
// messages (an encoder sample, a truth sample, a completed LiDAR revolution, ...). A consumer
// asks for the message types it knows (Get<M>, or a Subscribers table) and never sees the
// others, so a new sensor with a new message type changes no consumer.
//
// Messages are not copied: each entry points at storage its sensor owns, valid until the next
// Step. Types are told apart by the address of a per-type tag (no RTTI).
#ifndef ODOLAB_SIM_STEP_EVENTS_H_
#define ODOLAB_SIM_STEP_EVENTS_H_

#include <functional>
#include <utility>
#include <vector>

namespace odolab::sim {

// The identity of message type M: the address of a variable that exists once per type.
using MessageType = const void*;
template <typename M>
inline constexpr char kMessageTag = 0;
template <typename M>
constexpr MessageType MessageTypeOf() {
  return &kMessageTag<M>;
}

class StepEvents {
 public:
  struct Entry {
    MessageType type;
    const void* message;
  };

  // Appends 'message' (which must stay valid until the next Clear).
  template <typename M>
  void Put(const M& message) {
    entries_.push_back({MessageTypeOf<M>(), &message});
  }
  // Returns the first message of type M this step, or nullptr.
  template <typename M>
  const M* Get() const {
    for (const Entry& e : entries_) {
      if (e.type == MessageTypeOf<M>()) return static_cast<const M*>(e.message);
    }
    return nullptr;
  }
  const std::vector<Entry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }
  // Forgets the step's messages (keeps the storage).
  void Clear() { entries_.clear(); }

 private:
  std::vector<Entry> entries_;
};

// Subscribers: callbacks by message type, called in the order the messages were emitted.
class Subscribers {
 public:
  // Calls 'callback' with every message of type M delivered from now on.
  template <typename M>
  void On(std::function<void(const M&)> callback) {
    handlers_.push_back({MessageTypeOf<M>(), [callback = std::move(callback)](const void* m) {
                           callback(*static_cast<const M*>(m));
                         }});
  }
  // Calls the subscribers of 'message' (of type M).
  template <typename M>
  void Deliver(const M& message) const {
    Deliver(StepEvents::Entry{MessageTypeOf<M>(), &message});
  }
  void Deliver(const StepEvents::Entry& entry) const {
    for (const Handler& h : handlers_) {
      if (h.type == entry.type) h.call(entry.message);
    }
  }

 private:
  struct Handler {
    MessageType type;
    std::function<void(const void*)> call;
  };
  std::vector<Handler> handlers_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_STEP_EVENTS_H_
