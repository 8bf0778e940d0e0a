// Tests for mapper/base/input_file.h: inputs only from regular files of bounded size, and the
// UTF-8 check against a second implementation (glibc's mbrtowc in a UTF-8 locale).
#include "mapper/base/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <clocale>
#include <cstring>
#include <cwchar>
#include <filesystem>
#include <random>
#include <string>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/base/yaml_reader.h"
#include "tests/temp_files.h"

namespace odolab::base {
namespace {

namespace fs = std::filesystem;

TEST(InputFileTest, OnlyARegularFileOfBoundedSizeIsRead) {
  const fs::path dir = testing::FreshDir();
  const std::string file = testing::WriteFile(dir / "a.yaml", "name: a\n");
  EXPECT_EQ(ReadInputFile(file, "world file"), "name: a\n");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  for (const std::string& path : {(dir / "fifo").string(), std::string("/dev/zero"), dir.string(),
                                  (dir / "absent").string()}) {
    EXPECT_THROW(ReadInputFile(path, "world file"), InputError) << path;
  }
  EXPECT_THROW(ReadInputFile(file, "world file", 4), InputError) << "8 bytes, at most 4";
  try {
    ReadInputFile((dir / "fifo").string(), "drive script");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

// The second implementation: glibc's decoder, which rejects what RFC 3629 rejects.
bool GlibcSaysUtf8(const std::string& text) {
  std::mbstate_t state{};
  for (std::size_t at = 0; at < text.size();) {
    wchar_t c = 0;
    const std::size_t n = std::mbrtowc(&c, text.data() + at, text.size() - at, &state);
    if (n == static_cast<std::size_t>(-1) || n == static_cast<std::size_t>(-2)) return false;
    // glibc accepts the surrogates U+D800..U+DFFF and code points past U+10FFFF, which UTF-8
    // (RFC 3629) forbids.
    if ((c >= 0xD800 && c <= 0xDFFF) || c > 0x10FFFF) return false;
    at += n == 0 ? 1 : n;
  }
  return true;
}

TEST(InputFileTest, FindNonUtf8AgreesWithGlibcOnRandomBytes) {
  ASSERT_NE(std::setlocale(LC_CTYPE, "C.UTF-8"), nullptr);
  std::mt19937 rng(7);
  // Mostly UTF-8 pieces with some damage, so both answers occur often.
  const std::vector<std::string> pieces = {
      "a",    "\n",       "\xc3\xa9",     "\xe2\x82\xac",     "\xf0\x9f\x98\x80",
      "\xff", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82",
      "\x80", "\xc3"};
  int bad = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const int count = static_cast<int>(rng() % 6);
    for (int i = 0; i < count; ++i) text += pieces[rng() % pieces.size()];
    const auto found = FindNonUtf8(text);
    ASSERT_EQ(!found.has_value(), GlibcSaysUtf8(text)) << EscapeBytes(text);
    bad += found.has_value();
  }
  EXPECT_GT(bad, 5000);
  EXPECT_LT(bad, 15000);
  std::setlocale(LC_CTYPE, "C");
}

TEST(InputFileTest, TheFirstBadByteIsNamedByLineAndColumn) {
  const auto found = FindNonUtf8("ok\ncaf\xe9 world");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->line, 2);
  EXPECT_EQ(found->column, 4);
  EXPECT_EQ(found->offset, 6u);
  EXPECT_EQ(found->Describe(), "byte 0xe9 at column 4 is not UTF-8");
  EXPECT_EQ(EscapeBytes("a\xff\\"), "a\\xff\\x5c");
}

TEST(InputFileTest, YamlThatIsNotUtf8IsBadInputNamingTheLine) {
  try {
    YamlValue::LoadString("name: ok\nlabel: caf\xe9\n", "w.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "w.yaml:2: byte 0xe9 at column 11 is not UTF-8");
  }
}

// A map image is read as far as its header declares: a 1 x 1 PGM on a 6 GB (sparse) file reads
// as one cell, from a few bytes.
TEST(InputFileTest, APgmIsReadOnlyAsFarAsItsHeaderDeclares) {
  const fs::path dir = testing::FreshDir();
  testing::WriteFile(dir / "tiny.pgm", std::string("P5\n1 1\n255\n") + '\0');
  fs::resize_file(dir / "tiny.pgm", 6ull << 30);
  testing::WriteFile(dir / "tiny.yaml",
                     "image: tiny.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                     "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  const OccupancyValues map = ReadMapServer((dir / "tiny.yaml").string());
  EXPECT_EQ(map.width, 1);
  EXPECT_EQ(map.height, 1);
  EXPECT_EQ(map.data.size(), 1u);
  // A folder named as the image is said to be one.
  testing::WriteFile(dir / "folder.yaml",
                     "image: .\nresolution: 0.05\norigin: [0, 0, 0]\n"
                     "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  try {
    ReadMapServer((dir / "folder.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace odolab::base
