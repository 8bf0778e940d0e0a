// Outputs are never half-written: each is written to a temporary name beside its destination and
// renamed over it once complete (rename is atomic within one file system).
#ifndef ODOLAB_TOOLS_CLI_ATOMIC_FILE_H_
#define ODOLAB_TOOLS_CLI_ATOMIC_FILE_H_

#include <fstream>
#include <string>

namespace cv {
class Mat;
}

namespace odolab::tools {

// Writes 'contents' to 'path' atomically. Throws std::runtime_error on failure.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Encodes 'image' in the format of the path's extension (.png, .pgm, ...) and writes it atomically.
void WriteImageAtomically(const std::string& path, const cv::Mat& image);

// A file written under a temporary name and renamed into place by Commit(); if it is destroyed
// uncommitted (an error, an interrupted run) the temporary is removed and 'path' is untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames into place. Throws std::runtime_error on failure.
  void Commit();

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_ATOMIC_FILE_H_
