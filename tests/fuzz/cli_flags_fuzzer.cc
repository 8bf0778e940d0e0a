// libFuzzer target: the command line, parsed as `odolab` parses it (tools/cli/cli_app.h) and
// converted into each command's options, without running the command. The input is the
// arguments, one per line. The contract: exit status 0 (the flags are fine) or 2 (bad input,
// one message), never an exception, never 1.
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_input.h"
#include "tools/cli/cli_app.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"odolab"};
  std::string current;
  for (const char c : odolab::fuzz::AsText(data, size)) {
    if (c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  if (!current.empty()) args.push_back(current);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream err;
  const int status = odolab::tools::OdolabMain(static_cast<int>(argv.size()), argv.data(),
                                               /*run=*/false, err, nullptr);
  if (status != 0 && status != 2) std::abort();  // a flag that is not bad input, yet failed
  return 0;
}
