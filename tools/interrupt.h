// Ctrl-C without lost data: SIGINT and SIGTERM only raise a flag, which long loops poll at safe
// points (a simulation step, a trial, a scan) and answer by throwing Interrupted, so that the
// stack unwinds through AtomicFile (removing its temporaries) and nothing is renamed into place.
// Outputs are written after the work, so an interrupted run leaves no partial file. A second
// signal kills the process at once (the shell's usual meaning).
#ifndef ODOLAB_TOOLS_INTERRUPT_H_
#define ODOLAB_TOOLS_INTERRUPT_H_

#include <stdexcept>
#include <string>

namespace odolab::tools {

// Thrown at a safe point after a signal; what() says where the run stopped.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& where) : std::runtime_error(where) {}
};

// Installs the handlers for SIGINT and SIGTERM (once, from main).
void InstallInterruptHandler();

// True once a signal has arrived (or RequestInterrupt was called).
bool InterruptRequested();

// Raises the flag as the handler does (for tests); ClearInterrupt lowers it.
void RequestInterrupt();
void ClearInterrupt();

// Throws Interrupted("<where>") if a signal has arrived.
void ThrowIfInterrupted(const std::string& where);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_INTERRUPT_H_
