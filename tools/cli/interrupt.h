// Ctrl-C without lost data: SIGINT and SIGTERM only cancel the process's CancelToken
// (tools/lab/cancel.h), which the commands hand to every long library loop; the loops poll it at
// safe points (a simulation step, a trial, a scan) and throw Cancelled, so that the stack
// unwinds through AtomicFile (removing its temporaries) and nothing is renamed into place.
// Outputs are written after the work, so an interrupted run leaves no partial file. A second
// signal kills the process at once (the shell's usual meaning).
#ifndef ODOLAB_TOOLS_CLI_INTERRUPT_H_
#define ODOLAB_TOOLS_CLI_INTERRUPT_H_

#include "tools/lab/cancel.h"

namespace odolab::tools {

// Installs the handlers for SIGINT and SIGTERM (once, from main).
void InstallInterruptHandler();

// The token the handlers cancel: the one the CLI's commands pass to the library.
CancelToken* ProcessCancelToken();

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_INTERRUPT_H_
