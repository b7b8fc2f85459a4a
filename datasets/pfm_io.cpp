// PFM reading and writing: colour in the named file, alpha in a greyscale sibling, every
// header field and the raster size checked, failures located by byte offset.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "datasets/file_bytes.hpp"
#include "datasets/image_io.hpp"
#include "datasets/input_error.hpp"

namespace zs {
namespace {

constexpr std::uint64_t kMaxSide = 1u << 20;

// One PFM file: 1 or 3 channels, rows top to bottom (flipped on the way in and out).
struct Planes {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;  // row-major from the top, `channels` per pixel
};

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float float_of(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::string encode(const Planes& p) {
  std::string out = std::string(p.channels == 3 ? "PF" : "Pf") + "\n" + std::to_string(p.width) + " " +
                    std::to_string(p.height) + "\n-1.0\n";
  const std::size_t header = out.size();
  const std::size_t row = static_cast<std::size_t>(p.width) * p.channels;
  out.resize(header + row * p.height * 4);
  char* dst = out.data() + header;
  for (int y = p.height - 1; y >= 0; --y) {  // PFM stores the bottom row first
    for (std::size_t i = 0; i < row; ++i) {
      const std::uint32_t u = bits_of(p.values[static_cast<std::size_t>(y) * row + i]);
      for (int b = 0; b < 4; ++b) *dst++ = static_cast<char>((u >> (8 * b)) & 0xffu);  // little endian
    }
  }
  return out;
}

class HeaderReader {
 public:
  HeaderReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  std::size_t at() const { return pos_; }
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const { fail_at_byte(path_, offset, what); }

  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  // The next whitespace-delimited token, after at least one whitespace byte.
  std::string_view token(const char* what) {
    if (pos_ >= bytes_.size()) fail(pos_, std::string("file ends before the ") + what);
    if (!space(bytes_[pos_])) fail(pos_, std::string("expected whitespace before the ") + what);
    while (pos_ < bytes_.size() && space(bytes_[pos_])) ++pos_;
    if (pos_ >= bytes_.size()) fail(pos_, std::string("file ends before the ") + what);
    start_ = pos_;
    while (pos_ < bytes_.size() && !space(bytes_[pos_])) ++pos_;
    return std::string_view(bytes_.data() + start_, pos_ - start_);
  }
  std::size_t token_start() const { return start_; }

  int side(const char* what) {
    const std::string_view t = token(what);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())  // from_chars rejects signs too
      fail(start_, std::string("the ") + what + " '" + std::string(t) + "' is not a positive integer");
    if (v == 0 || v > kMaxSide)
      fail(start_, std::string("the ") + what + " " + std::to_string(v) + " is outside 1.." + std::to_string(kMaxSide));
    return static_cast<int>(v);
  }

 private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_ = 2, start_ = 0;  // just past the magic
};

Planes decode(const std::string& path, const std::string& bytes) {
  HeaderReader in(path, bytes);
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != 'F' && bytes[1] != 'f'))
    in.fail(0, "not a PFM file (no 'PF' or 'Pf' magic)");
  Planes p;
  p.channels = bytes[1] == 'F' ? 3 : 1;
  p.width = in.side("width");
  p.height = in.side("height");
  const std::string_view scale_text = in.token("scale");
  double scale = 0;
  const auto [end, ec] = std::from_chars(scale_text.data(), scale_text.data() + scale_text.size(), scale);
  if (ec != std::errc() || end != scale_text.data() + scale_text.size() || !std::isfinite(scale) || scale == 0)
    in.fail(in.token_start(), "the scale '" + std::string(scale_text) + "' is not a finite non-zero number");
  // Exactly one whitespace byte ends the header: the raster may begin with bytes that look like it.
  if (in.at() >= bytes.size() || !HeaderReader::space(bytes[in.at()]))
    in.fail(in.at(), "expected one whitespace byte after the scale");
  const std::uint64_t raster = in.at() + 1;
  const std::uint64_t row = static_cast<std::uint64_t>(p.width) * p.channels;
  const std::uint64_t need = row * static_cast<std::uint64_t>(p.height) * 4;
  const std::uint64_t have = bytes.size() - raster;
  if (have < need)
    in.fail(bytes.size(), "raster truncated: " + std::to_string(p.width) + "x" + std::to_string(p.height) + "x" +
                              std::to_string(p.channels) + " floats need " + std::to_string(need) +
                              " bytes from byte " + std::to_string(raster) + ", the file has " + std::to_string(have));
  if (have > need) in.fail(raster + need, std::to_string(have - need) + " unexpected bytes after the raster");

  const bool little = scale < 0;
  p.values.resize(row * p.height);
  const auto* src = reinterpret_cast<const unsigned char*>(bytes.data() + raster);
  for (int y = p.height - 1; y >= 0; --y) {
    for (std::uint64_t i = 0; i < row; ++i, src += 4) {
      const std::uint32_t u = little ? (std::uint32_t(src[0]) | std::uint32_t(src[1]) << 8 | std::uint32_t(src[2]) << 16 |
                                        std::uint32_t(src[3]) << 24)
                                     : (std::uint32_t(src[3]) | std::uint32_t(src[2]) << 8 | std::uint32_t(src[1]) << 16 |
                                        std::uint32_t(src[0]) << 24);
      p.values[static_cast<std::size_t>(y) * row + i] = float_of(u);
    }
  }
  return p;
}

bool ends_with_pfm(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == ".pfm";
}

}  // namespace

std::string pfm_alpha_path(const std::string& path) {
  return (ends_with_pfm(path) ? path.substr(0, path.size() - 4) : path) + ".alpha.pfm";
}

void write_pfm(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("write_pfm(" + path + "): empty image");
  Planes colour{image.width, image.height, 3, {}}, alpha{image.width, image.height, 1, {}};
  colour.values.reserve(image.pixel_count() * 3);
  alpha.values.reserve(image.pixel_count());
  for (std::size_t p = 0; p < image.pixel_count(); ++p) {
    const float* px = image.rgba.data() + p * 4;
    colour.values.insert(colour.values.end(), px, px + 3);
    alpha.values.push_back(px[3]);
  }
  write_file_atomically(pfm_alpha_path(path), encode(alpha));
  write_file_atomically(path, encode(colour));
}

Image read_pfm(const std::string& path, bool* has_alpha) {
  const Planes colour = decode(path, read_file_bytes(path));
  Image image(colour.width, colour.height);
  for (std::size_t p = 0; p < image.pixel_count(); ++p)
    for (int c = 0; c < 3; ++c)
      image.rgba[p * 4 + c] = colour.values[p * colour.channels + (colour.channels == 3 ? c : 0)];

  const std::string alpha_path = pfm_alpha_path(path);
  std::error_code ec;
  const bool found = std::filesystem::is_regular_file(alpha_path, ec);
  if (found) {
    const Planes alpha = decode(alpha_path, read_file_bytes(alpha_path));
    if (alpha.channels != 1) fail_file(alpha_path, "alpha file of " + path + " is not a greyscale 'Pf'");
    if (alpha.width != colour.width || alpha.height != colour.height)
      fail_file(alpha_path, "alpha is " + std::to_string(alpha.width) + "x" + std::to_string(alpha.height) + " but " +
                                path + " is " + std::to_string(colour.width) + "x" + std::to_string(colour.height));
    for (std::size_t p = 0; p < image.pixel_count(); ++p) image.rgba[p * 4 + 3] = alpha.values[p];
  }
  if (has_alpha) *has_alpha = found;
  return image;
}

}  // namespace zs
