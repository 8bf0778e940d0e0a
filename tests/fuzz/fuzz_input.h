// Helpers for the libFuzzer targets: the loaders read files, so each input is written to a file
// in a folder of this process's own, and the contract is checked: bad input may throw
// base::InputError (the CLI's exit status 2) and nothing else. Any other exception escapes and
// libFuzzer reports it as a crash, as it does a sanitizer error.
#ifndef ODOLAB_TESTS_FUZZ_FUZZ_INPUT_H_
#define ODOLAB_TESTS_FUZZ_FUZZ_INPUT_H_

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "mapper/base/input_error.h"

namespace odolab::fuzz {

// A folder of this process's own under the temporary directory, removed at exit.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("odolab-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  static const bool removed_at_exit = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return true;
  }();
  (void)removed_at_exit;
  return dir;
}

// Writes 'bytes' to ScratchDir()/name and returns its path.
inline std::string WriteInput(std::string_view bytes, const std::string& name) {
  const std::filesystem::path path = ScratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs 'parse'; an InputError is the expected answer to bad input.
template <typename Parse>
void ExpectOnlyInputErrors(Parse&& parse) {
  try {
    parse();
  } catch (const base::InputError&) {
  }
}

}  // namespace odolab::fuzz

#endif  // ODOLAB_TESTS_FUZZ_FUZZ_INPUT_H_
