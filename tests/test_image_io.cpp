// Tests of image files (PFM round trip with alpha, PNG values as libpng reads them back, bad
// PFM headers located by byte offset) and of the image comparison figures.
#include <catch2/catch.hpp>

#include <png.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "datasets/image_io.hpp"
#include "datasets/input_error.hpp"
#include "test_support.hpp"
#include "zsweep/image/image.hpp"

namespace {

using Catch::Matchers::Contains;

std::string write_bytes(const std::filesystem::path& dir, const std::string& name, const std::string& bytes) {
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string floats_le(const std::vector<float>& v) {
  std::string out;
  for (float f : v) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int b = 0; b < 4; ++b) out += static_cast<char>((u >> (8 * b)) & 0xffu);
  }
  return out;
}

std::string floats_be(const std::vector<float>& v) {
  std::string out;
  for (float f : v) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int b = 3; b >= 0; --b) out += static_cast<char>((u >> (8 * b)) & 0xffu);
  }
  return out;
}

std::string pfm_error(const std::string& path) {
  try {
    zs::read_pfm(path);
  } catch (const zs::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// The 8-bit RGBA pixels of a PNG as libpng decodes them.
std::vector<std::uint8_t> read_png_rgba(const std::string& path, int& width, int& height) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()) != 0);
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr) != 0);
  width = static_cast<int>(png.width);
  height = static_cast<int>(png.height);
  return pixels;
}

}  // namespace

TEST_CASE("PFM round trip is bitwise exact, alpha included", "[io]") {
  const auto dir = zs::test::scratch_dir("pfm-roundtrip");
  zs::Image image(7, 5);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> any(-3.0f, 3.0f);
  for (float& v : image.rgba) v = any(rng);
  image.rgba[0] = -0.0f;
  image.rgba[1] = std::numeric_limits<float>::denorm_min();
  image.rgba[2] = std::numeric_limits<float>::infinity();
  image.rgba[3] = std::numeric_limits<float>::quiet_NaN();
  image.rgba[7] = 1e-30f;  // an alpha
  const std::string path = (dir / "frame.pfm").string();
  zs::write_pfm(path, image);
  CHECK(std::filesystem::exists(dir / "frame.alpha.pfm"));
  bool has_alpha = false;
  const zs::Image back = zs::read_pfm(path, &has_alpha);
  CHECK(has_alpha);
  REQUIRE(back.width == 7);
  REQUIRE(back.height == 5);
  CHECK(std::memcmp(back.rgba.data(), image.rgba.data(), image.rgba.size() * sizeof(float)) == 0);
  CHECK(zs::image_hash(back) == zs::image_hash(image));

  // The colour file is a standard little-endian PF with the bottom row first.
  const std::string bytes = read_bytes(path);
  const std::string header = "PF\n7 5\n-1.0\n";
  REQUIRE(bytes.size() == header.size() + 7 * 5 * 3 * 4);
  CHECK(bytes.compare(0, header.size(), header) == 0);
  CHECK(bytes.compare(header.size(), 12, floats_le({image.pixel(0, 4)[0], image.pixel(0, 4)[1], image.pixel(0, 4)[2]})) == 0);
  const std::string alpha = read_bytes((dir / "frame.alpha.pfm").string());
  CHECK(alpha.compare(0, 11, "Pf\n7 5\n-1.0") == 0);

  // Without its sibling, alpha reads as 0 and the caller is told.
  std::filesystem::remove(dir / "frame.alpha.pfm");
  const zs::Image colour_only = zs::read_pfm(path, &has_alpha);
  CHECK_FALSE(has_alpha);
  CHECK(colour_only.pixel(3, 2)[3] == 0.0f);
  CHECK(std::memcmp(colour_only.pixel(3, 2), image.pixel(3, 2), 3 * sizeof(float)) == 0);
}

TEST_CASE("PFM reads big-endian and greyscale files written elsewhere", "[io]") {
  const auto dir = zs::test::scratch_dir("pfm-foreign");
  // 2x2, rows bottom first: bottom row (1, 2), top row (3, 4); whitespace separators vary.
  const std::string grey = write_bytes(dir, "grey.pfm", "Pf 2\t2\n1.0\n" + floats_be({1, 2, 3, 4}));
  const zs::Image g = zs::read_pfm(grey);
  CHECK(g.pixel(0, 0)[0] == 3);
  CHECK(g.pixel(1, 0)[1] == 4);
  CHECK(g.pixel(0, 1)[2] == 1);
  CHECK(g.pixel(1, 1)[0] == 2);
  CHECK(g.pixel(1, 1)[3] == 0);
  const std::string colour = write_bytes(dir, "be.pfm", "PF\n1 1\n2.5\n" + floats_be({0.25f, 0.5f, 8.0f}));
  const zs::Image c = zs::read_pfm(colour);
  CHECK(c.pixel(0, 0)[0] == 0.25f);  // |scale| is ignored
  CHECK(c.pixel(0, 0)[2] == 8.0f);
}

TEST_CASE("malformed PFM files are rejected with byte offsets", "[io]") {
  const auto dir = zs::test::scratch_dir("pfm-bad");
  const std::string one = floats_le({1, 2, 3});
  struct Case {
    const char* name;
    std::string bytes;
    std::size_t offset;
    const char* says;
  };
  const std::vector<Case> cases{
      {"magic.pfm", "P6\n1 1\n255\n" + one, 0, "magic"},
      {"tiny.pfm", "P", 0, "magic"},
      {"ends.pfm", "PF", 2, "ends before the width"},
      {"nospace.pfm", "PFX 1 1 -1\n", 2, "whitespace"},
      {"zero_width.pfm", "PF\n0 1\n-1\n", 3, "outside 1.."},
      {"signed.pfm", "PF\n-1 1\n-1\n", 3, "not a positive integer"},
      {"word_height.pfm", "PF\n1 x\n-1\n" + one, 5, "height 'x'"},
      {"huge.pfm", "PF\n1 99999999\n-1\n", 5, "outside 1.."},
      {"scale.pfm", "PF\n1 1\nabc\n" + one, 7, "scale 'abc'"},
      {"zero_scale.pfm", "PF\n1 1\n0\n" + one, 7, "non-zero"},
      {"no_raster_space.pfm", "PF\n1 1\n-1", 9, "whitespace byte after the scale"},
      {"truncated.pfm", "PF\n1 1\n-1\n" + one.substr(0, 8), 18, "raster truncated"},
      {"trailing.pfm", "PF\n1 1\n-1\n" + one + "junk", 22, "4 unexpected bytes"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes(dir, c.name, c.bytes);
    const std::string message = pfm_error(path);
    INFO(c.name << ": " << message);
    CHECK_THAT(message, Contains(path + ": byte " + std::to_string(c.offset) + ": "));
    CHECK_THAT(message, Contains(c.says));
  }
  // An alpha sibling that does not fit its colour file.
  const std::string colour = write_bytes(dir, "pair.pfm", "PF\n1 1\n-1\n" + one);
  const std::string alpha = write_bytes(dir, "pair.alpha.pfm", "Pf\n2 1\n-1\n" + floats_le({1, 1}));
  const std::string message = pfm_error(colour);
  CHECK_THAT(message, Contains(alpha + ": "));
  CHECK_THAT(message, Contains("2x1"));
}

TEST_CASE("PNG holds each channel clamped and rounded to 8 bits", "[io]") {
  const auto dir = zs::test::scratch_dir("png");
  zs::Image image(3, 2);
  const std::vector<float> values{0.0f, 1.0f, 0.5f, 0.25f,  -1.0f,        2.0f,  std::numeric_limits<float>::quiet_NaN(), 1.0f / 255,
                                  0.999f, 0.001f, 0.002f, 100.0f / 255, 0.75f, 0.1f, 0.9f,                                  0.3f,
                                  0.6f,  0.7f,  0.8f,   1.0f / 510,   0.2f,  0.4f, 0.05f,                                   0.95f};
  REQUIRE(values.size() == image.rgba.size());
  image.rgba.assign(values.begin(), values.end());
  const std::string path = (dir / "out.png").string();
  zs::write_png(path, image);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> got = read_png_rgba(path, w, h);
  REQUIRE(w == 3);
  REQUIRE(h == 2);
  REQUIRE(got.size() == values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    const int want = !(v > 0) ? 0 : v >= 1 ? 255 : static_cast<int>(std::lround(v * 255.0));
    INFO("channel value " << i << " = " << v);
    CHECK(static_cast<int>(got[i]) == want);
  }
  CHECK(got[2] == 128);  // 127.5 rounds up

  zs::write_png(path, image, zs::PngAlpha::Opaque);
  const std::vector<std::uint8_t> opaque = read_png_rgba(path, w, h);
  for (std::size_t p = 0; p < 6; ++p) {
    CHECK(opaque[p * 4 + 3] == 255);
    CHECK(opaque[p * 4] == got[p * 4]);
  }
}

TEST_CASE("write_image chooses the format by extension", "[io]") {
  const auto dir = zs::test::scratch_dir("write-image");
  zs::Image image(2, 2);
  image.rgba[0] = 0.5f;
  zs::write_image((dir / "a.png").string(), image);
  CHECK(read_bytes((dir / "a.png").string()).compare(1, 3, "PNG") == 0);
  zs::write_image((dir / "b.PFM").string(), image);
  CHECK(std::filesystem::exists(dir / "b.alpha.pfm"));
  CHECK(zs::read_pfm((dir / "b.PFM").string()).rgba == image.rgba);
  CHECK_THROWS_AS(zs::write_image((dir / "c.jpg").string(), image), zs::InputError);
  CHECK_THROWS_AS(zs::write_image((dir / "noext").string(), image), zs::InputError);
  CHECK_FALSE(std::filesystem::exists(dir / "c.jpg"));
}

TEST_CASE("compare_images figures on hand-made images", "[io]") {
  zs::Image a(2, 2), b(2, 2);
  b.pixel(0, 0)[0] = 0.5f;         // off by 0.5
  b.pixel(1, 0)[2] = 0.00390625f;  // 1/256: not over 1/255
  b.pixel(0, 1)[3] = 0.0078125f;   // 1/128: over
  const zs::ImageDiff d = zs::compare_images(a, b);
  const double sum_sq = 0.25 + 1.0 / 65536 + 1.0 / 16384;
  CHECK(d.max_abs == 0.5);
  CHECK(d.rmse == std::sqrt(sum_sq / 16));
  CHECK(d.psnr == Approx(20 * std::log10(1 / std::sqrt(sum_sq / 16))).epsilon(1e-15));  // folding may differ by an ulp
  CHECK(d.pixels_over_1_255 == 2);
  CHECK(d.non_finite == 0);

  const zs::ImageDiff same = zs::compare_images(b, b);
  CHECK(same.max_abs == 0);
  CHECK(same.rmse == 0);
  CHECK(same.psnr == std::numeric_limits<double>::infinity());
  CHECK(same.pixels_over_1_255 == 0);

  zs::Image bright = a, brighter = a;
  bright.pixel(1, 1)[1] = 1.5f;
  brighter.pixel(1, 1)[1] = 3.0f;
  CHECK(zs::compare_images(bright, brighter).max_abs == 1.5);
  CHECK(zs::compare_images(bright, brighter, true).max_abs == 0);

  zs::Image broken = a;
  broken.pixel(1, 1)[0] = std::numeric_limits<float>::quiet_NaN();
  const zs::ImageDiff nan = zs::compare_images(a, broken);
  CHECK(nan.non_finite == 1);
  CHECK(nan.pixels_over_1_255 == 1);
  CHECK(nan.max_abs == std::numeric_limits<double>::infinity());
}
