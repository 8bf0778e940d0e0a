#include "tools/cli/output_set.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "mapper/base/input_error.h"

namespace odolab::tools {
namespace {

namespace fs = std::filesystem;

// Unique within the process; with the pid, unique among concurrent runs.
std::atomic<unsigned> g_next_temporary{0};

std::string Reason(int error) { return std::strerror(error); }

// fsync of a closed file, by name (an ofstream has no descriptor).
bool SyncFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  return ::close(fd) == 0 && synced;
}

}  // namespace

OutputSet::OutputSet(fs::path dir, std::vector<std::string> names, const CancelToken* cancel,
                     std::string flag)
    : dir_(dir.empty() ? fs::path(".") : std::move(dir)),
      names_(std::move(names)),
      cancel_(cancel),
      flag_(std::move(flag)) {
  struct stat info {};
  if (::stat(dir_.c_str(), &info) == 0 && !S_ISDIR(info.st_mode)) {
    throw base::InputError(flag_, 0, "", "'" + dir_.string() + "' exists and is not a folder");
  }
  for (const std::string& name : names_) RequireReplaceable(dir_ / name, flag_);
  // The folder, made now (the chain of missing parents remembered, to remove if nothing lands).
  for (fs::path d = dir_; !d.empty() && ::stat(d.c_str(), &info) != 0; d = d.parent_path()) {
    created_dirs_.push_back(d);
    if (d == d.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    created_dirs_.clear();
    throw std::runtime_error("cannot create the folder '" + dir_.string() + "': " + ec.message());
  }
  // Can files be made there? Checked before the work, not after it.
  const fs::path probe = dir_ / (".odolab." + std::to_string(::getpid()) + ".probe." +
                                 std::to_string(g_next_temporary.fetch_add(1)));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    const int error = errno;
    RemoveTemporaries();
    throw std::runtime_error("cannot write in '" + dir_.string() + "': " + Reason(error));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void OutputSet::RequireReplaceable(const fs::path& path, const std::string& flag) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    throw base::InputError(flag, 0, "",
                           "'" + path.string() +
                               "' is not a regular file (a device, pipe, socket or folder); "
                               "odolab replaces only regular files");
  }
}

OutputSet::~OutputSet() {
  if (!committed_) RemoveTemporaries();
}

void OutputSet::RemoveTemporaries() {
  for (Staged& s : staged_) {
    if (s.stream) s.stream->close();
    ::unlink(s.temporary.c_str());
  }
  staged_.clear();
  // Folders this set made, if they stayed empty (rmdir refuses any other).
  for (const fs::path& d : created_dirs_) ::rmdir(d.c_str());
}

OutputSet::Staged& OutputSet::Stage(const std::string& name) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) {
    throw std::logic_error("OutputSet: '" + name + "' is not one of the command's outputs");
  }
  for (const Staged& s : staged_) {
    if (s.name == name) throw std::logic_error("OutputSet: '" + name + "' staged twice");
  }
  Staged s;
  s.name = name;
  s.temporary = dir_ / (".odolab." + std::to_string(::getpid()) + "." +
                        std::to_string(g_next_temporary.fetch_add(1)) + "." + name);
  staged_.push_back(std::move(s));
  return staged_.back();
}

void OutputSet::Write(const std::string& name, const std::string& contents) {
  const Staged& s = Stage(name);
  std::FILE* file = std::fopen(s.temporary.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("cannot write '" + Path(name).string() + "': " + Reason(errno));
  }
  int error = 0;
  if (std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) error = errno;
  if (error == 0 && std::fflush(file) != 0) error = errno;
  if (error == 0 && ::fsync(::fileno(file)) != 0) error = errno;
  if (std::fclose(file) != 0 && error == 0) error = errno;
  if (error != 0) {
    throw std::runtime_error("cannot write '" + Path(name).string() + "': " + Reason(error));
  }
}

void OutputSet::WriteImage(const std::string& name, const cv::Mat& image) {
  const std::string extension = fs::path(name).extension().string();
  std::vector<unsigned char> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(extension, image, bytes);
  } catch (const cv::Exception&) {
    encoded = false;
  }
  if (!encoded) {
    throw std::runtime_error("cannot encode an image as '" + extension + "' for '" +
                             Path(name).string() + "'");
  }
  Write(name, std::string(bytes.begin(), bytes.end()));
}

std::ostream& OutputSet::Stream(const std::string& name) {
  Staged& s = Stage(name);
  s.stream = std::make_unique<std::ofstream>(s.temporary, std::ios::binary | std::ios::trunc);
  if (!*s.stream) {
    throw std::runtime_error("cannot write '" + Path(name).string() + "': " + Reason(errno));
  }
  return *s.stream;
}

std::string OutputSet::StagePath(const std::string& name) { return Stage(name).temporary; }

void OutputSet::Commit() {
  if (IsCancelled(cancel_)) throw Cancelled("before the outputs were written");
  for (Staged& s : staged_) {
    if (!s.stream) continue;
    s.stream->flush();
    const bool good = static_cast<bool>(*s.stream);
    const int error = errno;
    s.stream->close();
    if (!good || !*s.stream || !SyncFile(s.temporary)) {
      throw std::runtime_error("cannot write '" + Path(s.name).string() +
                               "': " + Reason(good ? errno : error));
    }
  }
  for (const Staged& s : staged_) {
    struct stat info {};
    if (::stat(s.temporary.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
      throw std::runtime_error("cannot write '" + Path(s.name).string() + "': it was not made");
    }
  }
  // All written and checked: now into place, together. An exclusive lock on the folder keeps two
  // runs committing into it at once from interleaving their files (each run's set lands whole;
  // the later one wins).
  const int dir_fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) ::flock(dir_fd, LOCK_EX);
  struct Unlock {
    int fd;
    ~Unlock() {
      if (fd >= 0) ::close(fd);  // closing releases the lock
    }
  } unlock{dir_fd};
  for (const Staged& s : staged_) {
    if (std::rename(s.temporary.c_str(), Path(s.name).c_str()) != 0) {
      throw std::runtime_error("cannot rename '" + s.temporary.string() + "' to '" +
                               Path(s.name).string() + "': " + Reason(errno));
    }
  }
  committed_ = true;
  for (const std::string& name : names_) {
    const bool written = std::any_of(staged_.begin(), staged_.end(),
                                     [&](const Staged& s) { return s.name == name; });
    if (!written) ::unlink(Path(name).c_str());  // a stale file of an earlier run
  }
  staged_.clear();
  created_dirs_.clear();
}

}  // namespace odolab::tools
