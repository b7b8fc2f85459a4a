// DatasetCache: per dataset, the loaded mesh and its hash, topology, face octree and scene; per
// (dataset, size, optics) the image hash of the 1-thread `original`. Each is built on first use.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "datasets/registry.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/render/render_options.hpp"
#include "zsweep/render/scene.hpp"
#include "zsweep/sweep/face_octree.hpp"

namespace zs::bench {

struct BenchDataset {
  std::string spec;
  std::string error;  // non-empty once any stage failed; every case on it reports this
  std::unique_ptr<Dataset> data;
  std::uint64_t mesh_hash = 0;  // FNV-1a 64 over the points, scalars and tets bytes
  Scene scene;                  // points into data->mesh
  std::unique_ptr<MeshTopology> topo;
  std::unique_ptr<FaceOctree> octree;
  // (size, quadrature points) → hash of `original` at one thread, or 0 with ref_error set.
  std::map<std::tuple<int, std::string>, std::uint64_t> reference;  // by (size, optics)
  std::map<std::tuple<int, std::string>, std::string> reference_error;
};

// 64-bit FNV-1a of the mesh's points, scalars and tets, in that order.
std::uint64_t mesh_hash(const TetMesh& mesh);

class DatasetCache {
 public:
  // Loads the mesh (and checks it) on first use; failures are recorded, never thrown.
  BenchDataset& mesh(const std::string& spec);
  // The mesh plus its topology, and its face octree when `octree` is set.
  BenchDataset& prepared(const std::string& spec, bool octree);
  // The reference image hash for this size and integrator; sets `error` when it failed.
  std::uint64_t reference_hash(BenchDataset& d, int size, const RenderOptions& like, std::string& error);
  // Every dataset touched so far, in name order.
  std::vector<const BenchDataset*> loaded() const;

 private:
  std::map<std::string, std::unique_ptr<BenchDataset>> sets_;
};

}  // namespace zs::bench
