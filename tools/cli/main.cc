// odolab: the launcher. It installs the SIGINT/SIGTERM handler first, then loads the program
// proper (the odolab_app module beside it: tools/cli/cli_app.h) and runs it.
//
// Why two parts: the program links OpenCV, FFmpeg, GDAL, OSMesa and LLVM (about 250 shared
// libraries), which the dynamic loader takes 0.2-0.3 s to map and relocate before any of the
// program's own code can run. A signal in that time took the default action (exit 143, or a
// killed shell pipeline with nothing said). This launcher needs only the C and C++ runtimes, so
// its handler is in place within a millisecond of exec; a signal during the loading that
// follows cancels the token, and the program stops before its work with exit 130.
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <string>

#include "tools/cli/interrupt.h"

namespace {

constexpr int kExitFailure = 1;
constexpr const char* kModule = "libodolab_app.so";
using Entry = int (*)(int, const char* const*, odolab::tools::CancelToken*);

// The folder of this executable (the module is built and installed beside it).
std::string ExecutableDir() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  const std::string exe(path, static_cast<std::size_t>(n));
  return exe.substr(0, exe.rfind('/'));
}

}  // namespace

int main(int argc, char** argv) {
  odolab::tools::InstallInterruptHandler();
  const std::string module = ExecutableDir() + "/" + kModule;
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    std::fprintf(stderr, "odolab: failed: cannot load %s: %s\n", module.c_str(), ::dlerror());
    return kExitFailure;
  }
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "OdolabAppMain"));
  if (entry == nullptr) {
    std::fprintf(stderr, "odolab: failed: %s has no OdolabAppMain\n", module.c_str());
    return kExitFailure;
  }
  return entry(argc, argv, odolab::tools::ProcessCancelToken());
}
