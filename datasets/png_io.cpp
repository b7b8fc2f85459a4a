// 8-bit PNG writing through libpng's simplified API, which reports errors by return value
// (no setjmp/longjmp across C++ frames).
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "datasets/file_bytes.hpp"
#include "datasets/image_io.hpp"
#include "datasets/input_error.hpp"

namespace zs {
namespace {

std::uint8_t quantise(float v) {
  if (!(v > 0)) return 0;  // NaN too
  if (v >= 1) return 255;
  return static_cast<std::uint8_t>(std::lround(static_cast<double>(v) * 255.0));
}

}  // namespace

void write_png(const std::string& path, const Image& image, PngAlpha alpha) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("write_png(" + path + "): empty image");
  std::vector<std::uint8_t> pixels(image.pixel_count() * 4);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) pixels[i] = quantise(image.rgba[i]);
  if (alpha == PngAlpha::Opaque)
    for (std::size_t p = 0; p < image.pixel_count(); ++p) pixels[p * 4 + 3] = 255;

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  // First call sizes the buffer, the second fills it.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, pixels.data(), 0, nullptr))
    fail_file(path, std::string("PNG encoding failed: ") + png.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, pixels.data(), 0, nullptr))
    fail_file(path, std::string("PNG encoding failed: ") + png.message);
  bytes.resize(size);
  write_file_atomically(path, bytes);
}

}  // namespace zs
