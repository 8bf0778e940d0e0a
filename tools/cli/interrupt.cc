#include "tools/cli/interrupt.h"

#include <csignal>

namespace odolab::tools {
namespace {

// The process's own token: signals are process-wide, so this one lives here, at the CLI's edge,
// and never in the library.
CancelToken g_process_token;

extern "C" void OnSignal(int signal_number) {
  if (g_process_token.cancelled()) {
    // The second signal: the default action (terminate) now.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
  g_process_token.Cancel();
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

CancelToken* ProcessCancelToken() { return &g_process_token; }

}  // namespace odolab::tools
