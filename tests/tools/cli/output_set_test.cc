// OutputSet (tools/cli/output_set.h): a run's files land together or not at all.
#include "tools/cli/output_set.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::tools {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::ReadAll;
using testing::WriteFile;

// Every entry of 'dir' (hidden temporaries included), by name.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSetTest, NothingLandsUntilCommitAndAnUncommittedSetLeavesNoTrace) {
  const fs::path dir = FreshDir() / "new" / "out";
  {
    OutputSet files(dir, {"a.txt", "b.txt"}, nullptr);
    files.Write("a.txt", "A");
    files.Stream("b.txt") << "B";
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    EXPECT_FALSE(fs::exists(dir / "b.txt"));
  }  // an error or Ctrl-C: destroyed uncommitted
  EXPECT_FALSE(fs::exists(dir)) << "the folders it made are removed again";
  EXPECT_TRUE(fs::exists(dir.parent_path().parent_path()));
}

TEST(OutputSetTest, CommitPutsEveryFileInPlaceAndRemovesTheStaleOnes) {
  const fs::path dir = FreshDir();
  WriteFile(dir / "b.txt", "an earlier run's");
  WriteFile(dir / "mine.txt", "not an output name: left alone");
  OutputSet files(dir, {"a.txt", "b.txt", "c.txt"}, nullptr);
  files.Write("a.txt", "A");
  files.Stream("c.txt") << "C";
  files.Commit();
  EXPECT_EQ(ReadAll(dir / "a.txt"), "A");
  EXPECT_EQ(ReadAll(dir / "c.txt"), "C");
  EXPECT_FALSE(fs::exists(dir / "b.txt")) << "a stale output must not pass for this run's";
  EXPECT_EQ(ReadAll(dir / "mine.txt"), "not an output name: left alone");
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"a.txt", "c.txt", "mine.txt"}));
}

TEST(OutputSetTest, ANonRegularTargetIsBadInputBeforeAnyWork) {
  const fs::path dir = FreshDir();
  ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0600), 0);
  fs::create_symlink("/dev/null", dir / "null.png");
  fs::create_directories(dir / "folder.png");
  for (const char* name : {"fifo.json", "null.png", "folder.png"}) {
    EXPECT_THROW(OutputSet(dir, {"ok.txt", name}, nullptr), base::InputError) << name;
  }
  EXPECT_THROW(OutputSet::RequireReplaceable("/dev/null", "--out"), base::InputError);
  EXPECT_NO_THROW(OutputSet::RequireReplaceable(dir / "absent.png", "--out"));
  // A folder that is a file.
  WriteFile(dir / "file", "x");
  EXPECT_THROW(OutputSet(dir / "file", {"a.txt"}, nullptr), base::InputError);
  EXPECT_EQ(ReadAll(dir / "file"), "x");
}

TEST(OutputSetTest, TwoSetsInOneFolderNeverShareATemporary) {
  const fs::path dir = FreshDir();
  OutputSet first(dir, {"map.mp4", "metrics.json"}, nullptr);
  OutputSet second(dir, {"map.mp4", "metrics.json"}, nullptr);
  const std::string a = first.StagePath("map.mp4");
  const std::string b = second.StagePath("map.mp4");
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).extension(), ".mp4") << "a writer picks its format by the extension";
  WriteFile(a, "first video");
  WriteFile(b, "second video");
  first.Write("metrics.json", "first");
  second.Write("metrics.json", "second");
  first.Commit();
  second.Commit();
  // The later set wins whole: its video beside its metrics.
  EXPECT_EQ(ReadAll(dir / "map.mp4"), "second video");
  EXPECT_EQ(ReadAll(dir / "metrics.json"), "second");
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"map.mp4", "metrics.json"}));
}

TEST(OutputSetTest, ACancelledTokenStopsTheCommit) {
  const fs::path dir = FreshDir();
  CancelToken token;
  {
    OutputSet files(dir, {"a.txt"}, &token);
    files.Write("a.txt", "A");
    token.Cancel();
    EXPECT_THROW(files.Commit(), Cancelled);
  }
  EXPECT_TRUE(Entries(dir).empty());
}

TEST(OutputSetTest, AWriteThatFailsIsAnErrorAndLeavesNothing) {
  // A full disk, as RLIMIT_FSIZE makes one: writes past 64 kB fail (EFBIG). In a child, so that
  // the limit and the ignored SIGXFSZ do not reach the other tests.
  const fs::path dir = FreshDir();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 << 10, 64 << 10};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int status = 1;
    try {
      OutputSet files(dir, {"small.txt", "big.bin", "stream.csv"}, nullptr);
      files.Write("small.txt", "fits");
      files.Stream("stream.csv") << std::string(1 << 20, 'x');
      try {
        files.Write("big.bin", std::string(1 << 20, 'x'));
      } catch (const std::runtime_error& e) {
        status = std::string(e.what()).find("big.bin") != std::string::npos ? 2 : 3;
      }
      if (status == 2) {
        files.Commit();  // the stream's failure shows at commit
        status = 4;
      }
    } catch (const std::runtime_error& e) {
      status = std::string(e.what()).find("stream.csv") != std::string::npos ? 0 : 5;
    }
    ::_exit(status);
  }
  int status = -1;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error; 3/5: the message misnames the file; 4: "
                                       "a failed stream was committed";
  EXPECT_TRUE(Entries(dir).empty()) << "nothing of a failed set is left";
}

}  // namespace
}  // namespace odolab::tools
