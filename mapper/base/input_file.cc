#include "mapper/base/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "mapper/base/input_error.h"

namespace odolab::base {
namespace {

std::string Megabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

}  // namespace

std::uint64_t RequireRegularInput(const std::string& path, const std::string& what,
                                  std::uint64_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    const int error = errno;
    throw InputError(path, 0, "",
                     error == ENOENT ? "cannot open " + what
                                     : "cannot open " + what + ": " + std::strerror(error));
  }
  if (S_ISDIR(info.st_mode)) throw InputError(path, 0, "", "is a folder, not a " + what);
  if (!S_ISREG(info.st_mode)) {
    throw InputError(path, 0, "",
                     "is not a regular file (a pipe, device or socket); odolab reads a " + what +
                         " only from a regular file");
  }
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (size > max_bytes) {
    throw InputError(
        path, 0, "",
        "is " + Megabytes(size) + "; a " + what + " may be at most " + Megabytes(max_bytes));
  }
  return size;
}

std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::uint64_t max_bytes) {
  RequireRegularInput(path, what, max_bytes);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw InputError(path, 0, "", "cannot open " + what + ": " + std::strerror(errno));
  }
  std::string bytes;
  char buffer[65536];
  // Bounded even if the file grows while it is read.
  for (std::size_t n;
       bytes.size() <= max_bytes && (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) {
    bytes.append(buffer, n);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw InputError(path, 0, "", "cannot read " + what);
  if (bytes.size() > max_bytes) {
    throw InputError(path, 0, "", "grew past " + Megabytes(max_bytes) + " while it was read");
  }
  return bytes;
}

std::string NonUtf8::Describe() const {
  char text[64];
  std::snprintf(text, sizeof text, "byte 0x%02x at column %d is not UTF-8", byte, column);
  return text;
}

std::optional<NonUtf8> FindNonUtf8(const std::string& text) {
  int line = 1;
  std::size_t line_start = 0;
  const auto at = [&](std::size_t i) {
    return NonUtf8{i, line, static_cast<int>(i - line_start + 1),
                   static_cast<unsigned char>(text[i])};
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\n') {
        ++line;
        line_start = i + 1;
      }
      ++i;
      continue;
    }
    std::size_t length = 0;
    std::uint32_t code = 0, minimum = 0;
    if ((c & 0xE0) == 0xC0) {
      length = 2, code = c & 0x1F, minimum = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, code = c & 0x0F, minimum = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, code = c & 0x07, minimum = 0x10000;
    } else {
      return at(i);
    }
    if (i + length > text.size()) return at(i);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return at(i);
      code = (code << 6) | (next & 0x3F);
    }
    if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return at(i);
    i += length;
  }
  return std::nullopt;
}

std::string EscapeBytes(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out.push_back(ch);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace odolab::base
