// Tests for mapper/base/map_io.h.
#include "mapper/base/map_io.h"

#include <gtest/gtest.h>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::base {
namespace {

// Writes a 3 x 2 PGM (rows top first) and its YAML; returns the YAML path.
std::string WriteMap(const std::filesystem::path& dir, const std::string& yaml_extra,
                     const unsigned char (&pixels)[6]) {
  std::string pgm = "P5\n3 2\n255\n";
  pgm.append(reinterpret_cast<const char*>(pixels), 6);
  odolab::testing::WriteFile(dir / "m.pgm", pgm);
  return odolab::testing::WriteFile(dir / "m.yaml",
                                    "image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\n"
                                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                                        yaml_extra);
}

TEST(MapIoTest, ReadsTrinaryPixelsAsMapServerDoes) {
  const auto dir = odolab::testing::FreshDir();
  // Top row: occupied, free, unknown; bottom row: free, unknown, occupied.
  const unsigned char pixels[6] = {0, 254, 205, 254, 205, 0};
  const OccupancyValues map = ReadMapServer(WriteMap(dir, "negate: 0\n", pixels));
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(map.origin.x_m, -1.0);
  EXPECT_DOUBLE_EQ(map.origin.y_m, -2.0);
  // Row flip: the image's bottom row is iy = 0.
  EXPECT_EQ(map.at(0, 0), OccupancyValues::kFree);
  EXPECT_EQ(map.at(1, 0), OccupancyValues::kUnknown);  // 205: occ = 0.196, not < 0.196
  EXPECT_EQ(map.at(2, 0), OccupancyValues::kOccupied);
  EXPECT_EQ(map.at(0, 1), OccupancyValues::kOccupied);
  EXPECT_EQ(map.at(1, 1), OccupancyValues::kFree);
  EXPECT_EQ(map.at(2, 1), OccupancyValues::kUnknown);
}

TEST(MapIoTest, NegateSwapsOccupiedAndFree) {
  const auto dir = odolab::testing::FreshDir();
  const unsigned char pixels[6] = {0, 254, 205, 254, 205, 0};
  const OccupancyValues map = ReadMapServer(WriteMap(dir, "negate: true\n", pixels));
  EXPECT_EQ(map.at(0, 1), OccupancyValues::kFree);
  EXPECT_EQ(map.at(1, 1), OccupancyValues::kOccupied);
}

TEST(MapIoTest, BadMapFilesNameTheKey) {
  const auto dir = odolab::testing::FreshDir();
  const unsigned char pixels[6] = {0, 0, 0, 0, 0, 0};
  WriteMap(dir, "negate: 0\n", pixels);
  odolab::testing::WriteFile(dir / "typo.yaml",
                             "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                             "occupied_tresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  try {
    ReadMapServer((dir / "typo.yaml").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "occupied_tresh");
  }
  odolab::testing::WriteFile(dir / "nores.yaml",
                             "image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  EXPECT_THROW(ReadMapServer((dir / "nores.yaml").string()), InputError);
  odolab::testing::WriteFile(dir / "noimage.yaml",
                             "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  try {
    ReadMapServer((dir / "noimage.yaml").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "image");
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
}

// What the writer saves, map_server (and so our reader) loads back to the same three classes:
// in particular unknown stays unknown (the nav2 thresholds trap).
TEST(MapIoTest, WrittenMapsReloadToTheSameClasses) {
  const auto dir = odolab::testing::FreshDir();
  OccupancyValues map;
  map.width = 5;
  map.height = 2;
  map.resolution_m = 0.05;
  map.origin = {-1.5, 2.0, 0.0};
  map.data = {-1, 0, 20, 21, 64, 65, 100, 50, 5, -1};
  odolab::testing::WriteFile(dir / "m.pgm", EncodeMapServerPgm(map));
  odolab::testing::WriteFile(dir / "m.yaml", MapServerYaml(map, "m.pgm"));
  const OccupancyValues back = ReadMapServer((dir / "m.yaml").string());
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 2);
  EXPECT_DOUBLE_EQ(back.origin.x_m, -1.5);
  EXPECT_DOUBLE_EQ(back.resolution_m, 0.05);
  const std::vector<std::int8_t> expected = {-1, 0, 0, -1, -1, 100, 100, -1, 0, -1};
  EXPECT_EQ(back.data, expected);
  // The picture: free white, occupied black, the rest grey, row 0 at the top (iy = 1).
  const std::vector<std::uint8_t> picture = MapPicture(map);
  EXPECT_EQ(picture[0], 0);    // (0, 1) = 65
  EXPECT_EQ(picture[3], 255);  // (3, 1) = 5
  EXPECT_EQ(picture[5], 205);  // (0, 0) unknown
}

}  // namespace
}  // namespace odolab::base
