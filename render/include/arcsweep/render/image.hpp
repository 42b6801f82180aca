#pragma once
// An RGBA picture in memory (rows top to bottom, 8 bits per channel, not premultiplied), PNG
// files through libpng, and the pixel comparison the tests and the demo use.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <arcsweep/kernel/error.hpp>

namespace arcsweep::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, row 0 at the top
  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + 4 * (std::size_t(y) * std::size_t(width) + std::size_t(x)); }
};

/// Writes an 8-bit RGBA PNG; an Error{Io} naming `path` when it cannot.
std::optional<Error> write_png(const std::string& path, const Image& image);
/// Reads any PNG libpng reads (palette, grey, 16-bit, with or without alpha) as 8-bit RGBA; errors
/// name `path` (missing file, not a PNG, truncated data).
Result<Image> read_png(const std::string& path);

struct ImageDiff {
  long differing = 0;  ///< pixels where some channel differs by more than the threshold
  long total = 0;
  double share() const { return total ? double(differing) / double(total) : 0; }
};
/// Pixels of a and b whose colour differs by more than `threshold` (0..255) in some channel
/// (alpha included). The default, 64, is 25 % of full scale. An Error{Value} when the sizes differ.
Result<ImageDiff> compare(const Image& a, const Image& b, int threshold = 64);
/// A picture of where they differ: b faded to a light grey, the differing pixels red. pre: same size.
Image difference_picture(const Image& a, const Image& b, int threshold = 64);

}  // namespace arcsweep::render
