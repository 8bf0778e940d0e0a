// CancelToken: how a caller stops a long library loop (a run, a set of trials, a log replay) at
// a safe point, with no global state in the library. The caller owns the token and may Cancel()
// it from any thread, or from a signal handler (the flag is a lock-free atomic); each loop polls
// the token it was given (nullptr: never cancelled) and answers by throwing Cancelled, so that
// the stack unwinds and no partial output is committed. The CLI's SIGINT/SIGTERM handler cancels
// the process's token (tools/cli/interrupt.h).
#ifndef ODOLAB_TOOLS_LAB_CANCEL_H_
#define ODOLAB_TOOLS_LAB_CANCEL_H_

#include <atomic>
#include <stdexcept>
#include <string>

namespace odolab::tools {

class CancelToken {
 public:
  // Asks every loop holding this token to stop at its next safe point.
  void Cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  // Makes the token usable again.
  void Reset() { cancelled_.store(false, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "Cancel() must be signal-safe");
};

// Thrown by a cancelled loop; what() says where it stopped ("at simulated t = 12.03 s").
class Cancelled : public std::runtime_error {
 public:
  explicit Cancelled(const std::string& where) : std::runtime_error(where) {}
};

// Returns true if 'token' is given and cancelled.
inline bool IsCancelled(const CancelToken* token) { return token != nullptr && token->cancelled(); }

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CANCEL_H_
