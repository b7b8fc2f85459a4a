// Tests of TransferFunction evaluation and of transfer-function files: the authors' tables
// from the shared data, the JSON round trip, and malformed files located to their line.
#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"
#include "datasets/transfer_function_io.hpp"
#include "test_support.hpp"
#include "zsweep/optics/transfer_function.hpp"

namespace {

using Catch::Matchers::Contains;

std::string write_text(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    zs::read_transfer_function(path);
  } catch (const zs::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

bool same(const zs::Optical& a, const zs::Optical& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.kappa == b.kappa;
}

}  // namespace

TEST_CASE("TransferFunction::at interpolates and clamps, piece finds the interval", "[optics]") {
  const zs::TransferFunction tf{{0.2, 0.4, 1.0}, {{0, 0, 0, 1}, {1, 2, 4, 3}, {0, 0, 1, 0}}};
  CHECK(tf.at(-1.0).kappa == 1);
  CHECK(tf.at(0.2).kappa == 1);
  CHECK(tf.at(0.3).kappa == Approx(2.0).epsilon(1e-15));
  CHECK(tf.at(0.3).b == Approx(2.0).epsilon(1e-15));
  CHECK(tf.at(0.4).g == 2);
  CHECK(tf.at(0.7).b == Approx(2.5).epsilon(1e-15));
  CHECK(tf.at(3.0).b == 1);
  CHECK(tf.piece(0.0) == 0);
  CHECK(tf.piece(0.3) == 0);
  CHECK(tf.piece(0.4) == 1);  // a knot starts the piece to its right
  CHECK(tf.piece(0.9) == 1);
  CHECK(tf.piece(5.0) == 1);
  const zs::TransferFunction single{{0.5}, {{1, 1, 1, 2}}};
  CHECK(single.piece(0.9) == 0);
  CHECK(single.at(0.1).kappa == 2);
  CHECK(tf.check().empty());
}

TEST_CASE("the authors' SPX.TF reads as 256 knots without absorption", "[io]") {
  const std::string path = zs::test::shared_data("authors/SPX.TF");
  if (path.empty()) return;
  const zs::TransferFunctionFile f = zs::read_transfer_function(path);
  CHECK(f.unit == zs::LengthUnit::Diagonal);
  CHECK(f.tf.check().empty());
  REQUIRE(f.tf.knots.size() == 256);
  CHECK_FALSE(f.tf.has_absorption());
  CHECK(f.tf.knots[1] == 1 / 255.0);
  CHECK(f.tf.knots.back() == 1.0);
  CHECK(same(f.tf.values[0], {0, 0, 1, 0}));                   // "0 0 0 1"
  CHECK(same(f.tf.values[1], {1, 0.0158231487467675, 0, 0}));  // "1 1 0.0158231487467675 0"
  CHECK(same(f.tf.values[255], {1, 0.0158231487467675, 0, 0}));
}

TEST_CASE("the authors' cleanSPX.tf reads line for line", "[io]") {
  const std::string path = zs::test::shared_data("authors/cleanSPX.tf");
  if (path.empty()) return;
  const zs::TransferFunctionFile f = zs::read_transfer_function(path);
  REQUIRE(f.tf.knots.size() == 256);
  CHECK_FALSE(f.tf.has_absorption());
  CHECK(same(f.tf.values[18], {0, 1, 0.000933399516574542, 0}));        // "18 0 1 0.000933399516574542"
  CHECK(same(f.tf.values[19], {0.0100731612569061, 1, 0, 0}));          // "19 0.0100731612569061 1 0"
  CHECK(same(f.tf.values[65], {1, 0.674642826312155, 0, 0}));           // "65 1 0.674642826312155 0"
  CHECK(same(f.tf.values[255], {1, 0.147703729281768, 0, 0}));          // "255 1 0.147703729281768 0"
}

TEST_CASE("the authors' EXPANDED.TF equals SPX.TF to its six printed decimals", "[io]") {
  const std::string expanded_path = zs::test::shared_data("authors/EXPANDED.TF");
  const std::string spx_path = zs::test::shared_data("authors/SPX.TF");
  if (expanded_path.empty() || spx_path.empty()) return;
  const zs::TransferFunctionFile expanded = zs::read_transfer_function(expanded_path);
  const zs::TransferFunctionFile spx = zs::read_transfer_function(spx_path);
  CHECK(expanded.unit == zs::LengthUnit::Diagonal);
  REQUIRE(expanded.tf.knots == spx.tf.knots);
  for (std::size_t i = 0; i < spx.tf.knots.size(); ++i) {
    const zs::Optical& a = expanded.tf.values[i];
    const zs::Optical& b = spx.tf.values[i];
    CHECK(std::fabs(a.r - b.r) < 2e-6 / 255);
    CHECK(std::fabs(a.g - b.g) < 2e-6 / 255);
    CHECK(std::fabs(a.b - b.b) < 2e-6 / 255);
    CHECK(a.kappa == b.kappa);
  }
}

TEST_CASE("a sectioned .tf merges both sections' indices", "[io]") {
  const auto dir = zs::test::scratch_dir("tf-merge");
  const std::string path = write_text(dir, "merge.tf",
                                      "# two sections, different indices\r\n"
                                      "%voxel\r\n"
                                      "0 0 0 0   # black\r\n"
                                      "51 1 0.5 0.25\r\n"
                                      "\r\n"
                                      "%opacity\r\n"
                                      "0 0\r\n"
                                      "102 4\r\n"
                                      "255 1\r\n");
  const zs::TransferFunctionFile f = zs::read_transfer_function(path);
  REQUIRE(f.tf.knots == std::vector<double>{0.0, 51 / 255.0, 102 / 255.0, 1.0});
  CHECK(same(f.tf.values[0], {0, 0, 0, 0}));
  CHECK(f.tf.values[1].r == 1);
  CHECK(f.tf.values[1].kappa == 2);  // opacity halfway from 0 to 4
  CHECK(same(f.tf.values[2], {1, 0.5, 0.25, 4}));  // colour constant past its last index
  CHECK(same(f.tf.values[3], {1, 0.5, 0.25, 1}));
}

TEST_CASE("JSON transfer functions round-trip bit for bit", "[io]") {
  const auto dir = zs::test::scratch_dir("tf-json");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  zs::TransferFunction tf;
  for (int i = 0; i < 40; ++i) {
    tf.knots.push_back((i + unit(rng)) / 40.0);
    tf.values.push_back({unit(rng), unit(rng) * 1e-7, unit(rng) * 3e5, i % 3 == 0 ? 0.0 : unit(rng) / 3});
  }
  REQUIRE(tf.check().empty());
  for (zs::LengthUnit u : {zs::LengthUnit::World, zs::LengthUnit::Diagonal}) {
    const std::string path = (dir / "tf.json").string();
    zs::write_transfer_function_json(path, tf, u);
    const zs::TransferFunctionFile back = zs::read_transfer_function(path);
    CHECK(back.unit == u);
    REQUIRE(back.tf.knots == tf.knots);
    for (std::size_t i = 0; i < tf.knots.size(); ++i) CHECK(same(back.tf.values[i], tf.values[i]));
  }
  const zs::TransferFunction builtin = zs::builtin_transfer_function("default");
  zs::write_transfer_function_json((dir / "builtin.json").string(), builtin, zs::LengthUnit::Diagonal);
  const zs::TransferFunctionFile b = zs::read_transfer_function((dir / "builtin.json").string());
  CHECK(b.tf.knots == builtin.knots);
  zs::TransferFunction bad = builtin;
  bad.knots[2] = bad.knots[1];
  CHECK_THROWS_AS(zs::write_transfer_function_json((dir / "bad.json").string(), bad, zs::LengthUnit::World),
                  std::invalid_argument);
}

TEST_CASE("a hand-written JSON transfer function reads", "[io]") {
  const auto dir = zs::test::scratch_dir("tf-json-hand");
  const std::string path = write_text(dir, "hand.json",
                                      R"({"points": [{"kappa": 0, "rgb": [1, 0, 0], "s": 0},
                                                     {"s": 1, "rgb": [0, 0, 1.5], "kappa": 2e1}],
                                          "unit": "diagonal"})");
  const zs::TransferFunctionFile f = zs::read_transfer_function(path);
  CHECK(f.unit == zs::LengthUnit::Diagonal);
  REQUIRE(f.tf.knots == std::vector<double>{0.0, 1.0});
  CHECK(same(f.tf.values[1], {0, 0, 1.5, 20}));
}

TEST_CASE("malformed transfer-function files name the file and the line", "[io]") {
  const auto dir = zs::test::scratch_dir("tf-bad");
  struct Case {
    const char* name;
    const char* text;
    int line;
    const char* says;
  };
  const std::vector<Case> cases{
      {"decreasing.tf", "%opacity\n0 0\n10 1\n5 1\n%voxel\n0 1 1 1\n", 4, "ascend"},
      {"repeated.tf", "%opacity\n0 0\n%voxel\n0 1 1 1\n7 1 1 1\n7 0 0 0\n", 6, "repeated index 7"},
      {"range.tf", "%opacity\n0 0\n256 1\n%voxel\n0 1 1 1\n", 3, "outside 0..255"},
      {"fraction.tf", "%opacity\n0 0\n2.5 1\n%voxel\n0 1 1 1\n", 3, "not an integer"},
      {"no_voxel.tf", "# only opacity\n%opacity\n0 0\n255 1\n", 4, "no %voxel section"},
      {"no_opacity.tf", "%voxel\n0 1 1 1\n\n", 3, "no %opacity section"},
      {"word.tf", "%opacity\n0 0\n%voxel\n0 1 green 1\n", 4, "non-numeric token 'green'"},
      {"negative.tf", "%opacity\n0 0\n9 -0.5\n%voxel\n0 1 1 1\n", 3, "negative"},
      {"nan.tf", "%opacity\n0 nan\n%voxel\n0 1 1 1\n", 2, "NaN"},
      {"short.tf", "%opacity\n0 0\n%voxel\n0 1 1\n", 4, "index r g b"},
      {"orphan.tf", "# nothing yet\n0 0 0 1\n%voxel\n0 1 1 1\n", 2, "before any"},
      {"unknown.tf", "%opacity\n0 0\n%colour\n0 1 1 1\n", 3, "unknown section"},
      {"twice.tf", "%opacity\n0 0\n%voxel\n0 1 1 1\n%opacity\n1 0\n", 5, "second %opacity"},
      {"empty_section.tf", "%opacity\n%voxel\n0 1 1 1\n", 1, "no entries"},
      {"expanded.tf", "0 0 0 0 255\n1 0 255 4 0\n3 0 255 4 0\n", 3, "where 2 was expected"},
      {"expanded_short.tf", "0 0 0 0 255\n1 0 255 4 0\n", 2, "of 256 entries"},
      {"unknown_key.json", "{\"unit\": \"world\",\n \"points\": [{\"s\": 0, \"rgb\": [1, 1, 1], \"kappa\": 0}],\n \"gamma\": 2}\n", 3, "gamma: unknown key"},
      {"syntax.json", "{\"unit\": \"world\",\n \"points\": [\n  {\"s\": 0 \"rgb\": [1, 1, 1], \"kappa\": 0}]}\n", 3, "JSON syntax error"},
      {"negative.json", "{\"unit\": \"world\", \"points\": [\n{\"s\": 0, \"rgb\": [1, 1, 1], \"kappa\": 0},\n{\"s\": 1, \"rgb\": [1, 1, 1],\n \"kappa\": -1}]}", 4, "points[1].kappa: -1 is negative"},
      {"order.json", "{\"unit\": \"world\", \"points\": [\n{\"s\": 0.5, \"rgb\": [1, 1, 1], \"kappa\": 0},\n{\"s\": 0.5, \"rgb\": [1, 1, 1], \"kappa\": 0}]}", 3, "points[1].s: 0.5 not above"},
      {"no_unit.json", "\n{\"points\": [{\"s\": 0, \"rgb\": [1, 1, 1], \"kappa\": 0}]}", 2, "missing key \"unit\""},
      {"rgb.json", "{\"unit\": \"world\", \"points\": [{\"s\": 0,\n \"rgb\": [1, 1], \"kappa\": 0}]}", 2, "points[0].rgb: needs 3 numbers"},
      {"point_key.json", "{\"unit\": \"world\", \"points\": [{\"s\": 0, \"rgb\": [1, 1, 1], \"kappa\": 0,\n\"alpha\": 1}]}", 2, "points[0].alpha: unknown key"},
      {"bad_unit.json", "{\"unit\": \"metres\",\n \"points\": [{\"s\": 0, \"rgb\": [1, 1, 1], \"kappa\": 0}]}", 1, "neither"},
      {"duplicate.json", "{\"unit\": \"world\",\n\"unit\": \"world\", \"points\": []}", 2, "duplicate key"},
      {"string_number.json", "{\"unit\": \"world\", \"points\": [{\"s\": \"0\",\n \"rgb\": [1, 1, 1], \"kappa\": 0}]}", 1, "expected a number, found a string"},
      {"truncated.json", "{\"unit\": \"world\",\n \"points\": [\n", 3, "JSON syntax error"},
  };
  for (const Case& c : cases) {
    const std::string path = write_text(dir, c.name, c.text);
    const std::string message = error_of(path);
    INFO(c.name << ": " << message);
    CHECK_THAT(message, Contains(path + ":" + std::to_string(c.line) + ": "));
    CHECK_THAT(message, Contains(c.says));
  }
}

TEST_CASE("empty transfer-function files are refused by name", "[io]") {
  const auto dir = zs::test::scratch_dir("tf-empty");
  for (const char* text : {"", "   \n\n", "# just a comment\n\n"}) {
    const std::string path = write_text(dir, "empty.tf", text);
    const std::string message = error_of(path);
    CHECK_THAT(message, Contains(path + ": "));
    CHECK_THAT(message, Contains("empty"));
  }
}
