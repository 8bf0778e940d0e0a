// libFuzzer target: map_server maps, a YAML file and its image. The input is the YAML, a line
// "#PGM", then the image's bytes (written as map.pgm, which the seed YAMLs name).
#include "mapper/base/map_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = odolab::fuzz::AsText(data, size);
  constexpr std::string_view kSeparator = "\n#PGM\n";
  const std::size_t split = input.find(kSeparator);
  const std::string_view yaml = input.substr(0, split);
  const std::string_view pgm = split == std::string_view::npos
                                   ? std::string_view()
                                   : input.substr(split + kSeparator.size());
  odolab::fuzz::WriteInput(pgm, "map.pgm");
  const std::string path = odolab::fuzz::WriteInput(yaml, "map.yaml");
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::base::ReadMapServer(path); });
  return 0;
}
