#include "datasets/registry.hpp"

#include <charconv>
#include <filesystem>

#include "datasets/data_dir.hpp"
#include "datasets/generators.hpp"
#include "datasets/input_error.hpp"
#include "datasets/plot3d.hpp"
#include "zsweep/mesh/subdivide.hpp"

namespace zs {
namespace {

std::string shared_path(const std::string& name, const std::string& relative) {
  if (auto p = find_data_file(relative)) return *p;
  throw InputError("dataset '" + name + "' needs " + relative + " from the shared data directory, not found (looked in " +
                   data_dir_search_path() + ")");
}

std::string valid_names() {
  std::string s;
  for (const DatasetEntry& e : dataset_registry()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

}  // namespace

const std::vector<DatasetEntry>& dataset_registry() {
  static const std::vector<DatasetEntry> entries{
      {"spx", "SPX (the paper's), 12,936 tets, from spx.off", true, 0},
      {"spx1", "SPX subdivided 1:8 once, 103,488 tets", true, 0},
      {"spx2", "SPX subdivided 1:8 twice, 827,904 tets", true, 0},
      {"spx3", "SPX subdivided 1:8 three times, 6,623,232 tets", true, 0},
      {"bluntfin", "NASA Blunt Fin, PLOT3D density, 5 tets per hex (187,395)", true, 0},
      {"post", "NASA Liquid Oxygen Post, PLOT3D velocity magnitude, 5 tets per hex (513,375)", true, 0},
      {"gaussians", "generated: sum of seeded Gaussians on a jittered N^3 grid (5 tets per hex)", false, 32},
      {"marschner-lobb", "generated: Marschner-Lobb field on an N^3 grid (5 tets per hex)", false, 32},
      {"cube", "generated: homogeneous cube of N^3 hexes (analytic checks)", false, 8},
      {"ball", "generated: convex ball, scalar 1 - r/R", false, 8},
      {"nonconvex", "generated: two disjoint parts with a tunnel and a notch", false, 6},
  };
  return entries;
}

bool is_registry_name(const std::string& spec) {
  const std::string base = spec.substr(0, spec.find(':'));
  for (const DatasetEntry& e : dataset_registry())
    if (e.name == base) return true;
  return false;
}

Dataset load_dataset(const std::string& spec, const MeshReadOptions& options, int subdivide_levels) {
  Dataset d;
  d.name = spec;
  const std::string base = spec.substr(0, spec.find(':'));
  const DatasetEntry* entry = nullptr;
  for (const DatasetEntry& e : dataset_registry())
    if (e.name == base) entry = &e;

  if (!entry) {
    if (!std::filesystem::exists(spec))
      throw InputError(spec + ": no such file, and not a dataset name (valid names: " + valid_names() + ")");
    d.mesh = read_mesh_file(spec, options);
    d.source = spec;
  } else if (entry->needs_data_dir) {
    if (spec != base) throw InputError("dataset '" + base + "' takes no size (got '" + spec + "')");
    if (base.rfind("spx", 0) == 0) {
      d.source = shared_path(base, "spx.off");
      d.mesh = read_mesh_file(d.source);
      const int levels = base == "spx" ? 0 : base[3] - '0';
      if (levels > 0) d.mesh = subdivide(d.mesh, levels);
    } else {
      const bool fin = base == "bluntfin";
      const std::string xyz = shared_path(base, fin ? "plot3d/bluntfinxyz.bin" : "plot3d/postxyz.bin");
      const std::string q = shared_path(base, fin ? "plot3d/bluntfinq.bin" : "plot3d/postq.bin");
      const std::string field = !options.field.empty() ? options.field : (fin ? "density" : "velocity-magnitude");
      d.mesh = read_plot3d(xyz, q, field);
      d.source = xyz + " + " + q + " (" + field + ")";
    }
  } else {
    int n = entry->default_size;
    if (spec != base) {
      const std::string arg = spec.substr(base.size() + 1);
      const auto r = std::from_chars(arg.data(), arg.data() + arg.size(), n);
      if (r.ec != std::errc() || r.ptr != arg.data() + arg.size() || n < 1 || n > 512)
        throw InputError("dataset '" + spec + "': size must be an integer in [1, 512]");
    }
    d.generated = true;
    d.source = "generated (seeded)";
    if (base == "gaussians" || base == "marschner-lobb") {
      GridFieldSpec g;
      g.nx = g.ny = g.nz = n;
      g.field = base == "gaussians" ? GridField::Gaussians : GridField::MarschnerLobb;
      g.jitter = base == "gaussians" ? 0.2 : 0.0;
      d.mesh = generate_grid_field(g);
    } else if (base == "cube") {
      d.mesh = generate_cube(n, 2.0);
    } else if (base == "ball") {
      d.mesh = generate_ball(n + (n & 1), 1.0);
    } else {
      d.mesh = generate_nonconvex(std::max(3, n));
    }
  }
  if (subdivide_levels > 0) d.mesh = subdivide(d.mesh, subdivide_levels);
  return d;
}

}  // namespace zs
