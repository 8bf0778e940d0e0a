// Tests for tools/cli/sweep_emit.h: the scripts' text, checked by bash itself (quoting, syntax)
// and by the rules sbatch reads them with. Running them on Slurm and GNU parallel is
// tests/tools/cli/sweep_scheduler_test.sh.
#include "tools/cli/sweep_emit.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::tools {
namespace {

using odolab::testing::ReadAll;

// Runs 'command' with /bin/sh; returns its standard output and sets 'status'.
std::string Shell(const std::string& command, int& status) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    out.append(buffer.data(), n);
  }
  status = ::pclose(pipe);
  return out;
}

SweepEmitOptions Options(const std::filesystem::path& dir, const std::string& format) {
  SweepEmitOptions o;
  o.format = format;
  o.dir = dir.string();
  o.shards = 7;
  o.threads = 3;
  o.sweep_args = {"--experiment",     "radius", "--vary",
                  "floor.mu=0.5,0.9", "--set",  "robot.name=it's a \"test\" $HOME"};
  o.out_dir = (dir / "out put").string();
  o.odolab = "/opt/odolab/bin/odolab";
  o.workdir = "/home/a student/lab";
  return o;
}

TEST(SweepEmitTest, ShellQuoteGivesBashBackEveryWord) {
  for (const std::string word : {"plain", "floor.mu=0.5,0.9", "", "two words", "it's", "\"q\"",
                                 "$HOME", "`id`", "a\\b", "*", "tab\there", "new\nline", "!x"}) {
    int status = -1;
    EXPECT_EQ(Shell("printf %s " + ShellQuote(word), status), word) << ShellQuote(word);
    EXPECT_EQ(status, 0);
  }
  EXPECT_EQ(ShellQuote("floor.mu=0.5,0.9"), "floor.mu=0.5,0.9");  // readable when it can be
}

TEST(SweepEmitTest, SlurmArrayHasOneTaskPerShardAndDirectivesSbatchReads) {
  const auto dir = odolab::testing::FreshDir();
  const EmittedSweep emitted = EmitSweep(Options(dir, "slurm"));
  EXPECT_EQ(emitted.start, "bash " + dir.string() + "/submit.sh");
  EXPECT_EQ(emitted.files, (std::vector<std::string>{"shard.sh", "merge.sh", "sweep.sbatch",
                                                     "merge.sbatch", "submit.sh"}));
  for (const std::string& name : emitted.files) {
    int status = -1;
    Shell("bash -n " + (dir / name).string(), status);
    EXPECT_EQ(status, 0) << name << " is not valid bash";
  }
  // sbatch reads #SBATCH lines only before the first command.
  for (const char* name : {"sweep.sbatch", "merge.sbatch"}) {
    std::istringstream in(ReadAll(dir / name));
    std::vector<std::string> directives;
    bool command_seen = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("#SBATCH", 0) == 0) {
        EXPECT_FALSE(command_seen) << name << ": " << line << " comes after a command";
        directives.push_back(line);
      } else if (!line.empty() && line[0] != '#') {
        command_seen = true;
      }
    }
    if (std::string(name) == "sweep.sbatch") {
      EXPECT_NE(std::find(directives.begin(), directives.end(), "#SBATCH --array=0-6"),
                directives.end());
      EXPECT_NE(std::find(directives.begin(), directives.end(), "#SBATCH --cpus-per-task=3"),
                directives.end());
      EXPECT_NE(std::find(directives.begin(), directives.end(),
                          "#SBATCH --output=" + dir.string() + "/logs/shard-%a.log"),
                directives.end());
    }
  }
}

TEST(SweepEmitTest, ShardScriptRunsTheSweepsOwnWordsForShardK) {
  const auto dir = odolab::testing::FreshDir();
  SweepEmitOptions o = Options(dir, "parallel");
  // The executable, replaced: it prints its arguments, one per line.
  o.odolab = odolab::testing::WriteFile(dir / "echo_args", "#!/bin/sh\nprintf '%s\\n' \"$@\"\n");
  std::filesystem::permissions(o.odolab, std::filesystem::perms::owner_all);
  o.workdir = dir.string();
  EmitSweep(o);
  int status = -1;
  const std::string shard = Shell("bash " + (dir / "shard.sh").string() + " 5", status);
  EXPECT_EQ(status, 0);
  std::string expected = "sweep\n";
  for (const std::string& w : o.sweep_args) expected += w + "\n";
  expected += "--jobs\n3\n--shard\n5/7\n--out\n" + dir.string() + "/parts/shard-5\n";
  EXPECT_EQ(shard, expected);
  const std::string merge = Shell("bash " + (dir / "merge.sh").string(), status);
  EXPECT_EQ(status, 0);
  expected = "sweep\nmerge\n--out\n" + o.out_dir + "\n";
  for (int k = 0; k < 7; ++k) expected += dir.string() + "/parts/shard-" + std::to_string(k) + "\n";
  EXPECT_EQ(merge, expected);
  const std::string run = ReadAll(dir / "run.sh");
  EXPECT_NE(run.find("seq 0 6 | parallel --will-cite --joblog " + dir.string() +
                     "/parallel.joblog --resume-failed --halt soon,fail=1"),
            std::string::npos)
      << run;
}

TEST(SweepEmitTest, RefusesWhatAJobScriptCannotCarry) {
  const auto dir = odolab::testing::FreshDir();
  SweepEmitOptions o = Options(dir / "jobs", "pbs");
  EXPECT_THROW(EmitSweep(o), base::InputError);
  o.format = "slurm";
  for (const int shards : {0, kMaxEmittedShards + 1}) {
    o.shards = shards;
    EXPECT_THROW(EmitSweep(o), base::InputError) << shards;
  }
  o.shards = 2;
  o.dir = (dir / "my jobs").string();
  EXPECT_THROW(EmitSweep(o), base::InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "my jobs"));
  EXPECT_FALSE(std::filesystem::exists(dir / "jobs"));  // nothing half-written
}

}  // namespace
}  // namespace odolab::tools
