#pragma once

// Reads the 8-bit, non-interlaced PNGs our renderers write (grey, grey+alpha, RGB, RGBA) with zlib alone, so
// the tests can look at an image's pixels without an external tool such as ImageMagick.

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace slalom::test {

struct PngImage {
  int width = 0;
  int height = 0;
  int channels = 0;                 // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  std::vector<std::uint8_t> pixels; // rows top to bottom, `channels` bytes a pixel
};

// nullopt for anything that is not such a PNG (the tests then fail on it).
inline std::optional<PngImage> read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (file.size() < 8 || !std::equal(kSignature, kSignature + 8, file.begin())) return std::nullopt;
  const auto be32 = [&](std::size_t at) {
    return std::uint32_t{file[at]} << 24 | std::uint32_t{file[at + 1]} << 16 | std::uint32_t{file[at + 2]} << 8 | file[at + 3];
  };
  PngImage image;
  std::vector<std::uint8_t> compressed;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::uint32_t length = be32(at);
    if (at + 12 + length > file.size()) return std::nullopt;
    const std::string type(file.begin() + static_cast<long>(at) + 4, file.begin() + static_cast<long>(at) + 8);
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      if (length != 13) return std::nullopt;
      image.width = static_cast<int>(be32(data));
      image.height = static_cast<int>(be32(data + 4));
      const int bit_depth = file[data + 8], colour_type = file[data + 9], interlace = file[data + 12];
      const int channels[] = {1, 0, 3, 0, 2, 0, 4};
      if (bit_depth != 8 || colour_type > 6 || channels[colour_type] == 0 || interlace != 0) return std::nullopt;
      image.channels = channels[colour_type];
    } else if (type == "IDAT") {
      compressed.insert(compressed.end(), file.begin() + static_cast<long>(data), file.begin() + static_cast<long>(data + length));
    } else if (type == "IEND") {
      break;
    }
    at = data + length + 4;
  }
  if (image.width <= 0 || image.height <= 0 || image.channels == 0) return std::nullopt;
  const std::size_t stride = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels);
  std::vector<std::uint8_t> raw((stride + 1) * static_cast<std::size_t>(image.height));
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, compressed.data(), compressed.size()) != Z_OK || raw_size != raw.size()) return std::nullopt;

  // Undo the per-row filters (PNG spec section 9).
  image.pixels.resize(stride * static_cast<std::size_t>(image.height));
  const std::size_t bpp = static_cast<std::size_t>(image.channels);
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in_row = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &image.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? row - stride : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= bpp ? row[x - bpp] : 0, b = up ? up[x] : 0, c = (up && x >= bpp) ? up[x - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 0: break;
        case 1: predictor = a; break;
        case 2: predictor = b; break;
        case 3: predictor = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default: return std::nullopt;
      }
      row[x] = static_cast<std::uint8_t>(in_row[x] + predictor);
    }
  }
  return image;
}

// How many different pixel values the image holds: a cleared or blank frame has one or two.
inline std::size_t distinct_colours(const PngImage& image) {
  std::set<std::uint32_t> colours;
  const std::size_t bpp = static_cast<std::size_t>(image.channels);
  for (std::size_t i = 0; i + bpp <= image.pixels.size(); i += bpp) {
    std::uint32_t value = 0;
    for (std::size_t c = 0; c < bpp; ++c) value = value << 8 | image.pixels[i + c];
    colours.insert(value);
  }
  return colours.size();
}

}  // namespace slalom::test
