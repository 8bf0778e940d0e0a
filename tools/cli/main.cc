// odolab: the command line (tools/cli/cli_app.h).
#include <iostream>

#include "tools/cli/cli_app.h"
#include "tools/cli/interrupt.h"

namespace {

// SIGINT and SIGTERM are handled from the first instruction of the program: the executable's
// pre-initialisers run before every shared library's constructors (OpenCV and its
// dependencies take a few hundred ms to start), so a signal then still exits 130 with nothing
// written, not 143 from the default action.
void InstallEarly(int, char**, char**) { odolab::tools::InstallInterruptHandler(); }
__attribute__((section(".preinit_array"), used)) void (*const kInstallEarly)(int, char**,
                                                                             char**) = InstallEarly;

}  // namespace

int main(int argc, char** argv) {
  odolab::tools::InstallInterruptHandler();  // again, harmless: in case no pre-initialiser ran
  return odolab::tools::OdolabMain(argc, argv, true, std::cerr);
}
