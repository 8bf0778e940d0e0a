// SilencedStderr: stderr goes to /dev/null while it lives. libpng and FFmpeg (inside OpenCV)
// print their own lines ("libpng error: ...", "moov atom not found") before a decoder fails, and
// the user should get one message, odolab's.
#ifndef ODOLAB_MAPPER_BASE_SILENCED_STDERR_H_
#define ODOLAB_MAPPER_BASE_SILENCED_STDERR_H_

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace odolab::base {

class SilencedStderr {
 public:
  SilencedStderr() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~SilencedStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_SILENCED_STDERR_H_
