// The entry point of the odolab_app module (tools/cli/cli_app.h), which the launcher loads.
#include <iostream>

#include "tools/cli/cli_app.h"

extern "C" int OdolabAppMain(int argc, const char* const* argv,
                             odolab::tools::CancelToken* cancel) {
  return odolab::tools::OdolabMain(argc, argv, true, std::cerr, cancel);
}
