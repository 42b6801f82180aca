// PNG input and output through libpng, and the pixel comparison.
#include <arcsweep/render/image.hpp>

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace arcsweep::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp; the message is kept here for the Error.
struct PngErrors {
  std::string message;
};
void png_error_fn(png_structp png, png_const_charp msg) {
  if (auto* e = static_cast<PngErrors*>(png_get_error_ptr(png))) e->message = msg;
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

}  // namespace

std::optional<Error> write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    return Error{Error::Kind::Internal, "write_png: the image has no pixels or a wrong buffer size", path, 0};
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) return Error{Error::Kind::Io, "cannot write file", path, 0};
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return Error{Error::Kind::Internal, "libpng could not start", path, 0};
  }
  std::vector<png_bytep> rows(std::size_t(image.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Error{Error::Kind::Io, "PNG write failed: " + errors.message, path, 0};
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  for (int y = 0; y < image.height; ++y)
    rows[std::size_t(y)] = const_cast<png_bytep>(image.rgba.data() + std::size_t(y) * std::size_t(image.width) * 4);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0 || std::ferror(f.get())) return Error{Error::Kind::Io, "write failed", path, 0};
  return std::nullopt;
}

Result<Image> read_png(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) return Error{Error::Kind::Io, "cannot open file", path, 0};
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    return Error{Error::Kind::Syntax, "not a PNG file", path, 0};
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return Error{Error::Kind::Internal, "libpng could not start", path, 0};
  }
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error{Error::Kind::Syntax, "bad PNG data: " + errors.message, path, 0};
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, 1u << 15, 1u << 15);  // 32768 x 32768 at most
  png_read_info(png, info);
  const png_byte type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (!(type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image.width = int(png_get_image_width(png, info));
  image.height = int(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != std::size_t(image.width) * 4) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error{Error::Kind::Unsupported, "unexpected PNG layout", path, 0};
  }
  image.rgba.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
  rows.resize(std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) rows[std::size_t(y)] = image.rgba.data() + std::size_t(y) * std::size_t(image.width) * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

namespace {
bool differs(const std::uint8_t* a, const std::uint8_t* b, int threshold) {
  for (int c = 0; c < 4; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > threshold) return true;
  return false;
}
}  // namespace

Image difference_picture(const Image& a, const Image& b, int threshold) {
  Image out = b;
  for (std::size_t i = 0; i + 3 < out.rgba.size() && i + 3 < a.rgba.size(); i += 4) {
    if (differs(a.rgba.data() + i, b.rgba.data() + i, threshold)) {
      out.rgba[i] = 230, out.rgba[i + 1] = 0, out.rgba[i + 2] = 0;
    } else {
      for (int c = 0; c < 3; ++c) out.rgba[i + std::size_t(c)] = std::uint8_t(180 + b.rgba[i + std::size_t(c)] * 75 / 255);
    }
    out.rgba[i + 3] = 255;
  }
  return out;
}

Result<ImageDiff> compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    return Error{Error::Kind::Value,
                 "pictures of different sizes: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                     std::to_string(b.width) + "x" + std::to_string(b.height),
                 "", 0};
  ImageDiff d;
  d.total = long(a.width) * long(a.height);
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) d.differing += differs(a.rgba.data() + i, b.rgba.data() + i, threshold);
  return d;
}

}  // namespace arcsweep::render
