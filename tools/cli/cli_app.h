// odolab's command line as a function: flags in, library call, files out — no logic here, so
// that main() and the flags fuzzer (tests/fuzz/cli_flags_fuzzer.cc) parse the same way.
// Exit status: 0 success, 1 failure, 2 bad input (a file, a flag), 130 interrupted (SIGINT,
// SIGTERM).
#ifndef ODOLAB_TOOLS_CLI_CLI_APP_H_
#define ODOLAB_TOOLS_CLI_CLI_APP_H_

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "tools/lab/cancel.h"

namespace odolab::tools {

// Parses 'argv' and, if 'run', runs the command; messages go to 'err' (a command's own log goes
// to stderr, its results to stdout). Returns the exit status. With 'run' false only the flags
// are parsed and checked (CLI11, then each command's flag conversion): the fuzzer's entry.
// 'cancel' is the token the signal handler cancels (nullptr: never).
int OdolabMain(int argc, const char* const* argv, bool run, std::ostream& err, CancelToken* cancel);

// Runs the command of 'args' (the words after "odolab": {"calibrate", "radius", "--trials", "3"})
// and returns its result as the command's --json prints it (calibrate, score) or as it writes it
// (sweep and sweep merge: sweep.json), printing nothing; its log goes to 'log'. The commands
// without such a result are refused. Throws base::InputError for a bad flag (CLI11's message,
// naming the flag) or input, Cancelled when 'cancel' is cancelled, and what the command throws.
// The Python module's calibrate, sweep and score run through here, so they take the CLI's flags
// exactly.
nlohmann::json RunCommandForResult(const std::vector<std::string>& args, std::ostream& log,
                                   const CancelToken* cancel);

}  // namespace odolab::tools

// The entry point of the odolab_app module, which the `odolab` launcher loads (tools/cli/main.cc):
// OdolabMain with 'run' true and stderr.
extern "C" int OdolabAppMain(int argc, const char* const* argv, odolab::tools::CancelToken* cancel);

#endif  // ODOLAB_TOOLS_CLI_CLI_APP_H_
