#include "tools/interrupt.h"

#include <atomic>
#include <csignal>

namespace odolab::tools {
namespace {

// Lock-free, so safe to write from a signal handler.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnSignal(int signal_number) {
  if (g_interrupted.exchange(true)) {
    // The second signal: the default action (terminate) now.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool InterruptRequested() { return g_interrupted.load(std::memory_order_relaxed); }
void RequestInterrupt() { g_interrupted = true; }
void ClearInterrupt() { g_interrupted = false; }

void ThrowIfInterrupted(const std::string& where) {
  if (InterruptRequested()) throw Interrupted(where);
}

}  // namespace odolab::tools
