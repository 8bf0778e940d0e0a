// Outputs are never half-written: each is written to a temporary name beside its destination and
// renamed over it once complete (rename is atomic within one file system).
#ifndef ODOLAB_TOOLS_ATOMIC_FILE_H_
#define ODOLAB_TOOLS_ATOMIC_FILE_H_

#include <string>

namespace cv {
class Mat;
}

namespace odolab::tools {

// Writes 'contents' to 'path' atomically. Throws std::runtime_error on failure.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Encodes 'image' in the format of the path's extension (.png, .pgm, ...) and writes it atomically.
void WriteImageAtomically(const std::string& path, const cv::Mat& image);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ATOMIC_FILE_H_
