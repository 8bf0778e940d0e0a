// Input files as the bad-input promise needs them: a regular file (never a FIFO that blocks
// forever, a device that never ends, or a folder), of a bounded size, read once. Text that goes
// on into JSON or YAML must be UTF-8; Utf8Problem says where it is not.
#ifndef ODOLAB_MAPPER_BASE_INPUT_FILE_H_
#define ODOLAB_MAPPER_BASE_INPUT_FILE_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace odolab::base {

// The largest text input odolab reads whole (a world, robot, scenario, script, map_server YAML,
// a sweep part): 16 MiB. Logs are streamed and images are read as far as their headers declare.
inline constexpr std::uint64_t kMaxTextInputBytes = 16ull << 20;

// Throws InputError(label, 0, "", ...) unless 'path' names an existing regular file (after
// symbolic links) of at most 'max_bytes' bytes. 'what' names the kind of file in the message
// ("world file", "log file", ...). Returns the file's size.
std::uint64_t RequireRegularInput(const std::string& path, const std::string& what,
                                  std::uint64_t max_bytes);

// Reads the whole of a checked regular file (RequireRegularInput) of at most 'max_bytes'.
std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::uint64_t max_bytes = kMaxTextInputBytes);

// The first byte of 'text' that does not begin a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points past U+10FFFF are not UTF-8).
struct NonUtf8 {
  std::size_t offset = 0;
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in bytes
  unsigned char byte = 0;
  // "byte 0xff at column 7 is not UTF-8"
  std::string Describe() const;
};
std::optional<NonUtf8> FindNonUtf8(const std::string& text);

// 'text' with every byte that is not printable ASCII written as \xHH: for messages that quote
// untrusted text.
std::string EscapeBytes(const std::string& text);

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_INPUT_FILE_H_
