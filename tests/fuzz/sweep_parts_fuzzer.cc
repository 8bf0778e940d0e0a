// libFuzzer target: `odolab sweep merge` on one shard's folder. The input is the part's
// sweep.json, a line "--- trials.csv ---", then its trials.csv. Parts are input: every field
// and row is checked, so the only exceptions allowed are bad input, and the one failure a
// merged sweep may report after writing (a grid point with no valid trial).
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/fuzz/fuzz_input.h"
#include "tools/cli/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(odolab::fuzz::AsText(data, size));
  const std::string marker = "--- trials.csv ---\n";
  const std::size_t at = text.find(marker);
  const std::filesystem::path part = odolab::fuzz::ScratchDir() / "part";
  std::filesystem::create_directories(part);
  odolab::fuzz::WriteInput(text.substr(0, at), "part/sweep.json");
  odolab::fuzz::WriteInput(at == std::string::npos ? "" : text.substr(at + marker.size()),
                           "part/trials.csv");
  std::ostringstream log;
  odolab::fuzz::ExpectOnlyInputErrors([&] {
    try {
      odolab::tools::MergeSweep({part.string()}, (odolab::fuzz::ScratchDir() / "merged").string(),
                                log);
    } catch (const odolab::base::InputError&) {
      throw;
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).rfind("sweep: point ", 0) != 0) throw;
    }
  });
  return 0;
}
