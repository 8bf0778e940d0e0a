#include "mapper/base/map_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mapper/base/silenced_stderr.h"
#include "mapper/base/yaml_reader.h"

namespace odolab::base {

namespace {

// Why the image cannot be read, or "" when it may go to the decoder: anything but a PGM (P5,
// P2) or a PNG; a PGM whose header or data cannot make an image; a PNG declaring over 400 M
// pixels.
// Checked before OpenCV, which would print its own message for a truncated file besides failing.
std::string PgmProblem(const std::filesystem::path& path) {
  // Read lazily, only as far as the header and (plain PGM) the declared values go: a 1 x 1
  // header on a 6 GB (sparse) file costs a few bytes.
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return "cannot open it";
  std::string bytes;
  bool at_end = false;
  const auto have = [&](std::size_t count) {
    char buffer[65536];
    while (bytes.size() < count && !at_end) {
      const std::size_t n = std::fread(buffer, 1, sizeof buffer, file);
      bytes.append(buffer, n);
      at_end = n == 0;
    }
    return bytes.size() >= count;
  };
  struct Closer {
    std::FILE* file;
    ~Closer() { std::fclose(file); }
  } closer{file};
  // A PNG declares its size in the IHDR chunk: refuse a decompression bomb before decoding.
  if (have(24) && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
      bytes.compare(12, 4, "IHDR") == 0) {
    const auto be32 = [&](std::size_t at) {
      return (static_cast<unsigned long long>(static_cast<unsigned char>(bytes[at])) << 24) |
             (static_cast<unsigned long long>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
             (static_cast<unsigned long long>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
             static_cast<unsigned long long>(static_cast<unsigned char>(bytes[at + 3]));
    };
    const unsigned long long width = be32(16), height = be32(20);
    if (width * height > 400'000'000ULL) {
      return "PNG declares " + std::to_string(width) + " x " + std::to_string(height) +
             " pixels, more than 400 M";
    }
    return "";
  }
  // Only the two formats map_server maps come in reach OpenCV's decoders (whose other formats
  // would take any declared size on trust).
  if (!have(2) || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    return "not a PGM (P5 or P2) or PNG file";
  }
  std::size_t at = 2;
  // The header: width, height and maxval, separated by whitespace and '#' comments.
  const auto number = [&](long long& value) {
    while (have(at + 1)) {
      if (std::isspace(static_cast<unsigned char>(bytes[at]))) {
        ++at;
      } else if (bytes[at] == '#') {
        while (have(at + 1) && bytes[at] != '\n') ++at;
      } else {
        break;
      }
    }
    if (!have(at + 1) || !std::isdigit(static_cast<unsigned char>(bytes[at]))) return false;
    value = 0;
    while (have(at + 1) && std::isdigit(static_cast<unsigned char>(bytes[at]))) {
      // Saturated at 2^31, so that width x height (both checked below) cannot overflow.
      value = std::min<long long>(value * 10 + (bytes[at++] - '0'), 1LL << 31);
    }
    return true;
  };
  long long width = 0, height = 0, maxval = 0;
  if (!number(width) || !number(height) || !number(maxval)) return "PGM header is incomplete";
  if (width < 1 || height < 1 || maxval < 1 || maxval > 65535) {
    return "PGM header has width " + std::to_string(width) + ", height " + std::to_string(height) +
           ", maxval " + std::to_string(maxval);
  }
  if (width * height > 400'000'000) return "PGM would exceed 400 M pixels";
  const long long pixels = width * height;
  if (bytes[1] == '5') {
    // The data's size from the file's, without reading it.
    std::error_code ec;
    const auto size = static_cast<long long>(std::filesystem::file_size(path, ec));
    const long long need = pixels * (maxval > 255 ? 2 : 1);
    const long long data = ec ? 0 : size - static_cast<long long>(at) - 1;
    if (data < need) {
      return "PGM data ends after " + std::to_string(std::max(data, 0LL)) + " of " +
             std::to_string(need) + " bytes (" + std::to_string(width) + " x " +
             std::to_string(height) + ")";
    }
    return "";
  }
  for (long long i = 0; i < pixels; ++i) {
    long long v = 0;
    if (!number(v)) {
      return "plain PGM data ends after " + std::to_string(i) + " of " + std::to_string(pixels) +
             " values";
    }
    // Consumed values are not kept: the plain data may be large.
    if (at > (1u << 20)) {
      bytes.erase(0, at);
      at = 0;
    }
  }
  return "";
}

}  // namespace

OccupancyValues ReadMapServer(const std::string& yaml_path) {
  const YamlValue root = YamlValue::LoadFile(yaml_path);
  root.RequireMap(
      {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate", "mode"});

  OccupancyValues map;
  map.resolution_m = root["resolution"].Positive();
  const auto origin = root["origin"].Numbers<3>();
  map.origin = {origin[0], origin[1], origin[2]};
  const double occupied_thresh = root["occupied_thresh"].Double();
  const double free_thresh = root["free_thresh"].Double();
  if (occupied_thresh < 0.0 || occupied_thresh > 1.0) {
    root["occupied_thresh"].Fail("must lie in [0, 1]");
  }
  if (free_thresh < 0.0 || free_thresh > occupied_thresh) {
    root["free_thresh"].Fail("must lie in [0, occupied_thresh]");
  }
  // map_server parses negate as an int and falls back to a bool.
  const YamlValue negate_value = root["negate"];
  bool negate = false;
  try {
    negate = negate_value.Int() != 0;
  } catch (const InputError&) {
    negate = negate_value.Bool();
  }
  const std::string mode = root.Has("mode") ? root["mode"].String() : "trinary";
  if (mode != "trinary" && mode != "scale" && mode != "raw") {
    root["mode"].Fail("must be trinary, scale or raw, got '" + mode + "'");
  }

  // A relative image path is resolved from the YAML file's folder, as map_server does.
  const YamlValue image_value = root["image"];
  std::filesystem::path image_path = image_value.String();
  if (image_path.is_relative()) {
    image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(image_path, ec)) {
    image_value.Fail("image '" + image_path.string() + "' is a folder, not an image file");
  }
  if (!std::filesystem::exists(image_path, ec)) {
    image_value.Fail("image file '" + image_path.string() + "' does not exist");
  }
  if (!std::filesystem::is_regular_file(image_path, ec)) {
    image_value.Fail("image '" + image_path.string() +
                     "' is not a regular file (a pipe, device or socket)");
  }
  if (const std::string problem = PgmProblem(image_path); !problem.empty()) {
    image_value.Fail("image '" + image_path.string() + "': " + problem);
  }
  const cv::Mat image = [&] {
    const SilencedStderr quiet;
    try {
      return cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      return cv::Mat();  // a decoder's refusal: reported below as bad input
    }
  }();
  if (image.empty()) {
    image_value.Fail("cannot decode image '" + image_path.string() + "' (expected PGM or PNG)");
  }
  if (image.depth() != CV_8U) image_value.Fail("image must have 8-bit channels");

  map.width = image.cols;
  map.height = image.rows;
  map.data.assign(static_cast<std::size_t>(map.width) * map.height, OccupancyValues::kUnknown);
  const int channels = image.channels();
  const bool has_alpha = channels == 2 || channels == 4;
  const int colour_channels = has_alpha ? channels - 1 : channels;
  for (int row = 0; row < image.rows; ++row) {
    const std::uint8_t* pixel = image.ptr<std::uint8_t>(row);
    const int iy = map.height - 1 - row;  // image row 0 is the top of the map
    for (int col = 0; col < image.cols; ++col, pixel += channels) {
      // Trinary mode averages alpha in with the colour, as map_server does.
      double sum = 0.0;
      const int averaged = (mode == "trinary") ? channels : colour_channels;
      for (int c = 0; c < averaged; ++c) sum += pixel[c];
      const double shade = sum / averaged / 255.0;
      const double occ = negate ? shade : 1.0 - shade;
      std::int8_t value = OccupancyValues::kUnknown;
      if (mode == "raw") {
        const long raw = std::lround(shade * 255.0);
        value =
            (raw >= 0 && raw <= 100) ? static_cast<std::int8_t>(raw) : OccupancyValues::kUnknown;
      } else if (mode == "scale" && has_alpha && pixel[channels - 1] != 255) {
        value = OccupancyValues::kUnknown;
      } else if (occ > occupied_thresh) {
        value = OccupancyValues::kOccupied;
      } else if (occ < free_thresh) {
        value = OccupancyValues::kFree;
      } else if (mode == "scale") {
        value = static_cast<std::int8_t>(
            std::rint((occ - free_thresh) / (occupied_thresh - free_thresh) * 100.0));
      }
      map.data[static_cast<std::size_t>(iy) * map.width + col] = value;
    }
  }
  return map;
}

namespace {

// The map_server trinary pixel of a value (IsFree / IsOccupied), as nav2's tryWriteMapToFile
// writes them.
std::uint8_t TrinaryPixel(std::int8_t value) {
  if (IsFree(value)) return 254;
  if (IsOccupied(value)) return 0;
  return 205;
}

}  // namespace

std::string EncodeMapServerPgm(const OccupancyValues& map) {
  std::string out = "P5\n# odolab occupancy map\n" + std::to_string(map.width) + " " +
                    std::to_string(map.height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + static_cast<std::size_t>(map.width) * map.height);
  for (int iy = 0; iy < map.height; ++iy) {
    const int row = map.height - 1 - iy;
    for (int ix = 0; ix < map.width; ++ix) {
      out[header + static_cast<std::size_t>(row) * map.width + ix] =
          static_cast<char>(TrinaryPixel(map.at(ix, iy)));
    }
  }
  return out;
}

std::string MapServerYaml(const OccupancyValues& map, const std::string& image_file) {
  char text[512];
  std::snprintf(text, sizeof text,
                "image: %s\nmode: trinary\nresolution: %.9g\norigin: [%.9g, %.9g, %.9g]\n"
                "negate: 0\noccupied_thresh: %g\nfree_thresh: %g\n",
                image_file.c_str(), map.resolution_m, map.origin.x_m, map.origin.y_m,
                map.origin.yaw_rad, kOccupiedThresh, kFreeThresh);
  return text;
}

std::vector<std::uint8_t> MapPicture(const OccupancyValues& map) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(map.width) * map.height);
  for (int iy = 0; iy < map.height; ++iy) {
    const int row = map.height - 1 - iy;
    for (int ix = 0; ix < map.width; ++ix) {
      const std::uint8_t pgm = TrinaryPixel(map.at(ix, iy));
      pixels[static_cast<std::size_t>(row) * map.width + ix] = pgm == 254 ? 255 : pgm;
    }
  }
  return pixels;
}

}  // namespace odolab::base
