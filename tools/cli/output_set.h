// OutputSet: a run's files, committed together or not at all. Every file is staged under a
// hidden per-process temporary name in its folder (".odolab.PID.N.NAME", so two runs into one
// folder never share one), written and checked (every write, flush, fsync and close), and only
// Commit() renames the whole set into place, after all were written and after a last look at the
// cancel token, under a lock on the folder so that two runs committing into it at once do not
// interleave. Files the command may write but this run did not (a map.mp4 of an earlier run
// with --video) are removed on Commit, so no stale file passes for this run's. Destroyed
// uncommitted (an error, Ctrl-C), the set removes its temporaries and any folder it created.
//
// The targets are checked when the set is made, before any work: each must be absent or a
// regular file (never a device such as /dev/null, a FIFO or a folder, which renaming would
// replace), and the folder must be writable, so a sweep that cannot write its --out fails before
// its trials run.
#ifndef ODOLAB_TOOLS_CLI_OUTPUT_SET_H_
#define ODOLAB_TOOLS_CLI_OUTPUT_SET_H_

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tools/lab/cancel.h"

namespace cv {
class Mat;
}

namespace odolab::tools {

class OutputSet {
 public:
  // 'dir': the output folder (created now if absent). 'names': every file the command may write
  // in it. 'flag' names the option in messages (e.g. "--out"). Throws base::InputError for a
  // target that is not a regular file or a 'dir' that is not a folder, std::runtime_error when
  // the folder cannot be made or written.
  OutputSet(std::filesystem::path dir, std::vector<std::string> names, const CancelToken* cancel,
            std::string flag = "--out");
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Stages 'name' (one of the names) with 'contents'. Throws std::runtime_error on any failed
  // write (a full disk), naming the file and the reason.
  void Write(const std::string& name, const std::string& contents);
  // Stages 'image' encoded in the format of the name's extension (.png, .pgm).
  void WriteImage(const std::string& name, const cv::Mat& image);
  // Stages 'name' for writing as a stream (checked on Commit).
  std::ostream& Stream(const std::string& name);
  // Stages 'name' for a writer that opens the file itself (OpenCV's VideoWriter): returns the
  // temporary path, whose extension is the name's. The writer must have closed it before Commit.
  std::string StagePath(const std::string& name);

  // Renames every staged file into place and removes the names this run did not write. Throws
  // Cancelled if the token was cancelled (nothing is renamed), std::runtime_error on failure.
  void Commit();

  // Throws base::InputError naming 'flag' if 'path' exists (after symbolic links) and is not a
  // regular file: a device such as /dev/null, a FIFO, a socket or a folder is never replaced.
  static void RequireReplaceable(const std::filesystem::path& path, const std::string& flag);

  // The final path of 'name'.
  std::filesystem::path Path(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  struct Staged {
    std::string name;
    std::filesystem::path temporary;
    std::unique_ptr<std::ofstream> stream;  // for Stream()
  };
  Staged& Stage(const std::string& name);
  void RemoveTemporaries();

  std::filesystem::path dir_;
  std::vector<std::string> names_;
  const CancelToken* cancel_;
  std::string flag_;
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> created_dirs_;  // innermost first
  bool committed_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_OUTPUT_SET_H_
