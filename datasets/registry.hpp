// The dataset registry: named meshes a user can ask for instead of a path — the shared real
// datasets (through the data directory) and the project's own seeded generators.
#pragma once

#include <string>
#include <vector>

#include "datasets/mesh_file.hpp"
#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

struct DatasetEntry {
  std::string name;         // "spx2", "gaussians"
  std::string description;
  bool needs_data_dir = false;
  int default_size = 0;     // generators: cells per axis when no ":N" is given
};

struct Dataset {
  TetMesh mesh;
  std::string name;    // as resolved: "spx2", "gaussians:32", or the file path
  std::string source;  // where it came from: a file path, or "generated (seeded)"
  bool generated = false;
};

const std::vector<DatasetEntry>& dataset_registry();

// `spec` is a registry name (optionally "name:N" for generators), else a mesh file path.
// `subdivide` applies that many 1:8 subdivisions afterwards. Throws InputError naming the
// missing file or the unknown name (listing the valid ones).
Dataset load_dataset(const std::string& spec, const MeshReadOptions& options = {}, int subdivide = 0);

// True when `spec` names a registry entry rather than a file.
bool is_registry_name(const std::string& spec);

// The registry name used when a user gives none: generated, so it works without shared data.
inline constexpr const char* kDefaultDataset = "gaussians:32";

}  // namespace zs
