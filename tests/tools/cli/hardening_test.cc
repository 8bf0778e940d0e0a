// The bad-input promise under attack (issue #14), through the real binary: a full disk, two runs
// into one folder, stale files of an earlier run, a signal while the program is still loading.
// The table of single bad inputs is the README's (bad_input_table_test.cc).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_files.h"
#include "tools/cli/cli_app.h"
#include "tools/cli/render_command.h"

namespace {

namespace fs = std::filesystem;
using odolab::testing::FreshDir;
using odolab::testing::ReadAll;

struct CliResult {
  int status = -1;
  std::string err;
};

// Runs `odolab ARGS` through sh (so that 'prefix' can set limits), capturing stderr.
CliResult Odolab(const std::string& args, const std::string& prefix = "") {
  const std::string command =
      prefix + "exec " + std::string(ODOLAB_TEST_BINARY) + " " + args + " 2>&1 >/dev/null";
  CliResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    run.err.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// Every entry under 'dir', hidden temporaries included.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    names.push_back(e.path().lexically_relative(dir).string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(HardeningTest, AFullDiskLeavesNoUnplayableVideoAndNoOtherOutput) {
  // `ulimit -f` makes a full disk for this run alone: writes past 200 kB fail.
  const fs::path out = FreshDir() / "m";
  const CliResult run = Odolab("map --scenario tour --video --quiet --out " + out.string(),
                               "ulimit -f 200; trap '' XFSZ; ");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("map.mp4"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("moov"), std::string::npos) << "one message, odolab's: " << run.err;
  EXPECT_TRUE(Entries(out.parent_path()).empty()) << "whole or absent: nothing of the run";
}

TEST(HardeningTest, TwoVideoRunsIntoOneFolderLeaveOneWholeRun) {
  const fs::path dir = FreshDir();
  // The reference: each seed's run alone.
  for (const char* seed : {"1", "2"}) {
    ASSERT_EQ(Odolab(std::string("map --scenario tour --video --quiet --seed ") + seed + " --out " +
                     (dir / seed).string())
                  .status,
              0);
  }
  const fs::path shared = dir / "shared";
  const std::string a = "map --scenario tour --video --quiet --seed 1 --out " + shared.string();
  const std::string b = "map --scenario tour --video --quiet --seed 2 --out " + shared.string();
  const CliResult both = Odolab(a + " & " + ODOLAB_TEST_BINARY + " " + b + "; wait", "");
  ASSERT_EQ(both.status, 0) << both.err;
  const nlohmann::json metrics = nlohmann::json::parse(ReadAll(shared / "metrics.json"));
  const std::string winner = std::to_string(metrics["config"]["seed"].get<std::uint64_t>());
  ASSERT_TRUE(winner == "1" || winner == "2") << winner;
  // Every file of the folder is the winner's: the video beside its own metrics.
  for (const char* name : {"map.mp4", "map.pgm", "metrics.json", "compare.png"}) {
    EXPECT_EQ(ReadAll(shared / name), ReadAll(dir / winner / name)) << name;
  }
  for (const std::string& name : Entries(shared)) {
    EXPECT_NE(name.front(), '.') << "a temporary was left: " << name;
  }
}

TEST(HardeningTest, AnEarlierRunsFilesDoNotPassForThisRunsOwn) {
  const fs::path out = FreshDir() / "m";
  ASSERT_EQ(
      Odolab("map --scenario tour --video --pose-source both --quiet --out " + out.string()).status,
      0);
  ASSERT_TRUE(fs::exists(out / "map.mp4"));
  ASSERT_TRUE(fs::exists(out / "map_true_poses.pgm"));
  ASSERT_EQ(Odolab("map --scenario tour --quiet --out " + out.string()).status, 0);
  EXPECT_FALSE(fs::exists(out / "map.mp4"));
  for (const char* ext : {".pgm", ".yaml", ".png"}) {
    EXPECT_FALSE(fs::exists(out / (std::string("map_true_poses") + ext))) << ext;
  }
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  // A shard into a folder that held a complete sweep: its summaries go.
  const fs::path sweep = FreshDir() / "s";
  ASSERT_EQ(
      Odolab("sweep --experiment radius --vary floor.mu=0.5 --trials 2 --out " + sweep.string())
          .status,
      0);
  ASSERT_TRUE(fs::exists(sweep / "sweep.csv"));
  ASSERT_EQ(Odolab("sweep --experiment radius --vary floor.mu=0.5 --trials 2 --shard 0/2 --out " +
                   sweep.string())
                .status,
            0);
  EXPECT_EQ(Entries(sweep), (std::vector<std::string>{"sweep.json", "trials.csv"}));
}

// Whether process 'pid' has a handler for 'signal_number' (the SigCgt mask of /proc/PID/status).
bool CatchesSignal(pid_t pid, int signal_number) {
  std::istringstream status(ReadAll("/proc/" + std::to_string(pid) + "/status"));
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (signal_number - 1)) & 1;
    }
  }
  return false;
}

// Whether process 'pid' has mapped all of the program's libraries yet: OSMesa's LLVM, one of the
// last (a dependency of a dependency of the program the launcher loads after its handler).
bool LoadedTheProgram(pid_t pid) {
  return ReadAll("/proc/" + std::to_string(pid) + "/maps").find("libLLVM") != std::string::npos;
}

// A signal at any moment of a run, from the first moment the launcher has its handler (before it
// loads the program's 250 libraries) on, exits 130 with nothing written, never 143 from the
// default action. The moment is observed, not guessed: the test waits for the handler to show in
// /proc/PID/status, then signals at once or after a delay. The sweep (2000 trials, seconds on
// this machine's two cores) outlasts the longest delay: 50 trials, 0.1 s at 440 trials/s, had
// ended before the 400 ms one.
TEST(HardeningTest, ASignalWhileTheProgramLoadsExits130) {
  const fs::path dir = FreshDir();
  int while_loading = 0;
  for (const int delay_ms : {0, 0, 0, 50, 150, 400}) {
    const fs::path out = dir / std::to_string(while_loading) / std::to_string(delay_ms);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 2);
      const std::string out_text = out.string();
      ::execl(ODOLAB_TEST_BINARY, ODOLAB_TEST_BINARY, "sweep", "--experiment", "radius", "--vary",
              "floor.mu=0.5", "--trials", "2000", "--out", out_text.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    bool ready = false;
    for (int i = 0; i < 100000 && !ready; ++i) {
      ready = CatchesSignal(pid, SIGTERM);
      if (!ready) ::usleep(100);
    }
    ASSERT_TRUE(ready) << "the launcher never installed its handler";
    ::usleep(delay_ms * 1000);
    while_loading += delay_ms == 0 && !LoadedTheProgram(pid);
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status))
        << delay_ms << " ms: killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    if (WIFEXITED(status)) {
      EXPECT_EQ(WEXITSTATUS(status), 130) << delay_ms << " ms";
    }
    EXPECT_TRUE(Entries(out).empty()) << delay_ms << " ms";
  }
  // The handler comes before the program's libraries: a signal sent the moment it shows lands
  // while they load.
  EXPECT_GE(while_loading, 1);
}

TEST(HardeningTest, RenderAnswersASignalBeforeItCommits) {
  const fs::path out = FreshDir() / "w.png";
  odolab::tools::CancelToken token;
  token.Cancel();  // Ctrl-C while it drew
  odolab::tools::RenderCommandOptions options;
  options.world = "empty";
  options.out = out.string();
  options.cancel = &token;
  std::ostringstream log;
  EXPECT_THROW(odolab::tools::RunRenderCommand(options, log), odolab::tools::Cancelled);
  EXPECT_FALSE(fs::exists(out));
}

// A signal before the command began (while the program loaded) or as it finished: exit 130.
TEST(HardeningTest, ACancelledTokenBeforeTheCommandIsExit130AndNoFile) {
  const fs::path out = FreshDir() / "w.png";
  odolab::tools::CancelToken token;
  token.Cancel();
  const std::string out_text = out.string();
  const char* argv[] = {"odolab", "render", "--world", "empty", "--out", out_text.c_str()};
  std::ostringstream err;
  EXPECT_EQ(odolab::tools::OdolabMain(6, argv, true, err, &token), 130);
  EXPECT_EQ(err.str(), "odolab: interrupted before the command started; no partial file is left\n");
  EXPECT_FALSE(fs::exists(out));
}

// Memory the machine cannot give is a clear failure (exit 1, one message), never std::bad_alloc
// and an abort. `ulimit -v` caps the run's address space below what a 1.6 GiB map (allowed by
// the 2 GiB limit) needs. (AddressSanitizer reserves terabytes of address space: not there.)
TEST(HardeningTest, AFailedAllocationIsExit1WithOneMessage) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer cannot run under ulimit -v";
#else
  const fs::path dir = FreshDir();
  // Two scans 500 m apart: a grid of about 10,040 x 10,040 cells of 0.05 m, 1.5 GiB in all.
  odolab::testing::WriteFile(dir / "wide.log",
                             "FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 1.0 host 1.0\n"
                             "FLASER 3 1.0 1.0 1.0 500 500 0 500 500 0 2.0 host 2.0\n");
  const CliResult run =
      Odolab("replay --log " + (dir / "wide.log").string() + " --out " + (dir / "r").string(),
             "ulimit -v 1500000; ");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_EQ(run.err.substr(0, run.err.find('\n')),
            "odolab: failed: out of memory (the run needed more than this machine could give; no "
            "partial file is left)")
      << run.err;
  EXPECT_FALSE(fs::exists(dir / "r" / "map.pgm"));
#endif
}

}  // namespace
