// The rendering commands' user-facing options, run through the real binary: outputs create
// their directories, --threads defaults to every hardware thread and says so, compare reads PNG
// and refuses different sizes naming both, --background / --png-alpha, the VTK-style camera
// flags and file, --scalar-range, ParaView presets, and `zsweep convert` to .vtu.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "datasets/block_compression.hpp"
#include "datasets/image_io.hpp"
#include "datasets/vtu_reader.hpp"
#include "datasets/generators.hpp"
#include "mesh_checks.hpp"

#ifndef ZS_CLI_BINARY
#error "tests/CMakeLists.txt passes the zsweep binary's path as ZS_CLI_BINARY"
#endif

namespace {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out, err;
};

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs zsweep with `args` in `dir`; stdout and stderr captured.
Run zsweep(const fs::path& dir, const std::vector<std::string>& args) {
  std::string cmd = "cd " + quoted(dir.string()) + " && " + quoted(ZS_CLI_BINARY);
  for (const std::string& a : args) cmd += " " + quoted(a);
  cmd += " >stdout.txt 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [&](const char* name) {
    std::ifstream in(dir / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp("stdout.txt");
  r.err = slurp("stderr.txt");
  return r;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

}  // namespace

TEST_CASE("cli: outputs create their directories, and --threads defaults to all hardware threads", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-out-dirs");
  const Run r = zsweep(dir, {"render", "cube:2", "--size", "24", "--out", "a/b/c.png", "--stats", "d/e/stats.json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(dir / "a/b/c.png"));
  nlohmann::json stats;
  std::ifstream(dir / "d/e/stats.json") >> stats;
  REQUIRE(stats["inputs"]["options"]["threads"].get<unsigned>() == std::max(1u, std::thread::hardware_concurrency()));
  REQUIRE(nlohmann::json::parse(r.out)["inputs"]["options"]["threads"] == stats["inputs"]["options"]["threads"]);
  const Run one = zsweep(dir, {"render", "cube:2", "--size", "24", "--threads", "1"});
  REQUIRE(nlohmann::json::parse(one.out)["inputs"]["options"]["threads"] == 1);
  REQUIRE(zsweep(dir, {"render", "cube:2", "--threads", "some"}).code == 2);
}

TEST_CASE("cli: compare reads PNG and PFM, and refuses different sizes naming both", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-compare");
  for (const char* out : {"a.png", "b.png", "a.pfm", "small.pfm"})
    REQUIRE(zsweep(dir, {"render", "ball:4", "--size", std::string(out) == "small.pfm" ? "16" : "32", "--out", out}).code == 0);
  const Run same = zsweep(dir, {"compare", "a.png", "b.png"});
  INFO(same.err);
  REQUIRE(same.code == 0);
  REQUIRE(nlohmann::json::parse(same.out)["max_abs"] == 0.0);
  // The 8-bit PNG against the float PFM: within half a level in colour (alpha: opaque vs α).
  const zs::Image png = zs::read_image((dir / "a.png").string());
  const zs::Image pfm = zs::read_image((dir / "a.pfm").string());
  double worst = 0;
  for (std::size_t i = 0; i < png.rgba.size(); ++i)
    if (i % 4 != 3) worst = std::max(worst, double(std::fabs(png.rgba[i] - std::clamp(pfm.rgba[i], 0.0f, 1.0f))));
  REQUIRE(worst <= 0.5 / 255 + 1e-6);
  const Run sizes = zsweep(dir, {"compare", "a.pfm", "small.pfm"});
  REQUIRE(sizes.code == 1);
  REQUIRE_THAT(sizes.err, Catch::Matchers::Contains("a.pfm is 32x32, small.pfm is 16x16"));
  REQUIRE(sizes.out.empty());
}

TEST_CASE("cli: --background composites under the volume, --png-alpha keeps straight alpha", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-background");
  REQUIRE(zsweep(dir, {"render", "ball:4", "--size", "32", "--out", "plain.pfm"}).code == 0);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--size", "32", "--out", "white.png", "--background", "1", "1", "1"}).code == 0);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--size", "32", "--out", "alpha.png", "--png-alpha"}).code == 0);
  const zs::Image plain = zs::read_image((dir / "plain.pfm").string());
  const zs::Image white = zs::read_image((dir / "white.png").string());
  const zs::Image alpha = zs::read_image((dir / "alpha.png").string());
  std::size_t covered = 0;
  for (std::size_t p = 0; p < plain.pixel_count(); ++p) {
    const float a = plain.rgba[4 * p + 3];
    for (int c = 0; c < 3; ++c) {
      const float v = plain.rgba[4 * p + c];
      REQUIRE(white.rgba[4 * p + c] == Approx(std::min(1.0f, v + (1 - a))).margin(0.5 / 255 + 1e-6));
      if (a > 0.2f) REQUIRE(alpha.rgba[4 * p + c] == Approx(std::min(1.0f, v / a)).margin(0.5 / 255 + 1e-6));
    }
    REQUIRE(white.rgba[4 * p + 3] == 1);
    REQUIRE(alpha.rgba[4 * p + 3] == Approx(a).margin(0.5 / 255 + 1e-6));
    covered += a > 0.2f;
  }
  REQUIRE(covered > 100);
  // Off the ball: the background's white.
  REQUIRE(white.pixel(0, 0)[0] == 1);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--out", "x.png", "--png-alpha", "--background", "0", "0", "0"}).code == 2);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--out", "x.png", "--background", "2", "0", "0"}).code == 2);
}

TEST_CASE("cli: the VTK-style camera from flags and from a file give one view, --scalar-range, presets", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-camera");
  const std::vector<std::string> base{"render", "gaussians:6", "--size", "40", "--projection", "perspective"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Run flags = zsweep(dir, with({"--position", "4", "3", "5", "--focal-point", "0", "0.1", "0", "--view-up", "0", "0", "1",
                                      "--view-angle", "40", "--out", "flags.pfm"}));
  INFO(flags.err);
  REQUIRE(flags.code == 0);
  write_text(dir / "cam.json", R"({"CameraPosition": [4, 3, 5], "CameraFocalPoint": [0, 0.1, 0],
                                   "CameraViewUp": [0, 0, 1], "CameraViewAngle": 40})");
  const Run file = zsweep(dir, with({"--camera", "cam.json", "--out", "file.pfm"}));
  REQUIRE(file.code == 0);
  const nlohmann::json j = nlohmann::json::parse(file.out);
  REQUIRE(j["inputs"]["camera"]["position"] == nlohmann::json::array({4.0, 3.0, 5.0}));
  REQUIRE(j["inputs"]["camera"]["view_angle"] == 40.0);
  REQUIRE(j["results"]["image_hash"] == nlohmann::json::parse(flags.out)["results"]["image_hash"]);
  // A flag overrides the file.
  const Run moved = zsweep(dir, with({"--camera", "cam.json", "--position", "5", "3", "5"}));
  REQUIRE(moved.code == 0);
  REQUIRE(nlohmann::json::parse(moved.out)["results"]["image_hash"] != j["results"]["image_hash"]);
  // The camera inside the mesh is refused, naming the position.
  const Run inside = zsweep(dir, with({"--position", "0.5", "0.5", "0.5"}));
  REQUIRE(inside.code == 2);
  REQUIRE_THAT(inside.err, Catch::Matchers::Contains("points behind its eye"));
  REQUIRE(zsweep(dir, with({"--position", "1", "1"})).code == 2);
  // --scalar-range is recorded and changes the picture.
  const Run range = zsweep(dir, with({"--camera", "cam.json", "--scalar-range", "-1", "3"}));
  REQUIRE(range.code == 0);
  REQUIRE(nlohmann::json::parse(range.out)["inputs"]["scalar_range"] == nlohmann::json::array({-1.0, 3.0}));
  REQUIRE(nlohmann::json::parse(range.out)["results"]["image_hash"] != j["results"]["image_hash"]);
  REQUIRE(zsweep(dir, with({"--scalar-range", "3", "1"})).code == 2);
  // A ParaView preset as --tf, its opacity per --opacity-unit-distance.
  write_text(dir / "preset.json", R"([{"Name": "Blue Orange", "ColorSpace": "Lab",
      "RGBPoints": [0, 0.1, 0.2, 0.9, 1, 1, 0.5, 0], "Points": [0, 0, 0.5, 0, 1, 4, 0.5, 0]}])");
  const Run p1 = zsweep(dir, with({"--tf", "preset.json"}));
  const Run p2 = zsweep(dir, with({"--tf", "preset.json", "--opacity-unit-distance", "0.25"}));
  INFO(p1.err);
  REQUIRE(p1.code == 0);
  REQUIRE(p2.code == 0);
  REQUIRE(nlohmann::json::parse(p1.out)["inputs"]["transfer_function"]["name"] == "preset.json (Blue Orange)");
  REQUIRE(nlohmann::json::parse(p1.out)["results"]["image_hash"] != nlohmann::json::parse(p2.out)["results"]["image_hash"]);
}

TEST_CASE("cli: convert writes .vtu that reads back as the same mesh, and .vtu-only options are refused elsewhere", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-convert");
  for (const char* enc : {"ascii", "appended+zlib", "binary+lzma"}) {
    INFO(enc);
    const Run r = zsweep(dir, {"convert", "marschner-lobb:3", "m.vtu", "--encoding", enc});
    INFO(r.err);
    if (std::string(enc) == "binary+lzma" && !zs::compressor_available(zs::BlockCompressor::LZMA)) {
      REQUIRE(r.code == 2);
      continue;
    }
    REQUIRE(r.code == 0);
    zs::GridFieldSpec g;
    g.nx = g.ny = g.nz = 3;
    g.field = zs::GridField::MarschnerLobb;
    REQUIRE(zs::test::same_bytes(zs::read_vtu((dir / "m.vtu").string()).mesh, zs::generate_grid_field(g)));
  }
  REQUIRE(zsweep(dir, {"convert", "cube:1", "m.vtu", "--encoding", "ascii+zlib"}).code == 2);
  REQUIRE(zsweep(dir, {"convert", "cube:1", "m.xyz"}).code == 2);
  // --component and --cell-data are for .vtu only.
  REQUIRE(zsweep(dir, {"info", "m.vtu", "--component", "0"}).code == 0);
  const Run legacy = zsweep(dir, {"convert", "cube:1", "c.vtk"});
  REQUIRE(legacy.code == 0);
  const Run refused = zsweep(dir, {"info", "c.vtk", "--cell-data", "per-cell"});
  REQUIRE(refused.code == 1);
  REQUIRE_THAT(refused.err, Catch::Matchers::Contains("only available for .vtu/.pvtu files"));
}

TEST_CASE("cli: --turntable frames equal single renders of the same views, and --out-each writes each", "[cli]") {
  const fs::path dir = zs::test::scratch_dir("cli-turntable");
  const Run t = zsweep(dir, {"render", "ball:4", "--size", "32", "--threads", "2", "--rot-y", "10", "--turntable", "4",
                             "--out-each", "frames/f.pfm", "--out", "last.pfm"});
  INFO(t.err);
  REQUIRE(t.code == 0);
  const nlohmann::json r = nlohmann::json::parse(t.out)["results"];
  const nlohmann::json& frames = r["turntable"]["frames"];
  REQUIRE(frames.size() == 4);
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    REQUIRE(frames[i]["rot_y_deg"].get<double>() == 10 + 90.0 * i);
    REQUIRE(frames[i]["page_faults"].is_number_unsigned());
    sum += frames[i]["total_s"].get<double>();
    const Run single = zsweep(dir, {"render", "ball:4", "--size", "32", "--threads", "2", "--rot-y",
                                    std::to_string(10 + 90 * i), "--out", "single.pfm"});
    REQUIRE(single.code == 0);
    REQUIRE(nlohmann::json::parse(single.out)["results"]["image_hash"] == frames[i]["image_hash"]);
    char name[32];
    std::snprintf(name, sizeof name, "frames/f-%03d.pfm", i);
    REQUIRE(zs::image_hash(zs::read_image((dir / name).string())) ==
            zs::image_hash(zs::read_image((dir / "single.pfm").string())));
  }
  REQUIRE(r["turntable"]["mean_total_s"].get<double>() == Approx(sum / 4));
  REQUIRE(r["image_hash"] == frames[3]["image_hash"]);
  // The memory record's components add up to its accounted total.
  std::uint64_t components = 0;
  for (const auto& [name, bytes] : r["memory"]["components_bytes"].items()) components += bytes.get<std::uint64_t>();
  REQUIRE(components == r["memory"]["accounted_bytes"].get<std::uint64_t>());
  REQUIRE(r["memory"]["components_bytes"]["view_setup"].get<std::uint64_t>() == r["renderer_bytes"]["view_setup"]);
  // The face arrays count the faces found, not the room reserved for 4 per cell (the cells share
  // most of theirs): 12 bytes of vertex ids and 8 of cell ids per face.
  const auto& mem = r["memory"]["components_bytes"];
  const std::uint64_t cells = nlohmann::json::parse(t.out)["inputs"]["dataset_info"]["cells"].get<std::uint64_t>();
  const std::uint64_t faces = mem["topology_faces"].get<std::uint64_t>() / 12;
  REQUIRE(faces == mem["topology_face_cells"].get<std::uint64_t>() / 8);
  REQUIRE(faces > 2 * cells);
  REQUIRE(faces < 4 * cells);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--size", "32", "--turntable", "3", "--repeat", "2"}).code == 2);
  REQUIRE(zsweep(dir, {"render", "ball:4", "--size", "32", "--out-each", "x.pfm"}).code == 2);
}
