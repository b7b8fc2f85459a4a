// The benchmark's view of a dataset: the scene and camera `zsweep render NAME --size N
// --rot-y 30 --rot-x 20` sets up (built-in "default" transfer function per diagonal, orthographic).
#pragma once

#include <string>

#include "zsweep/mesh/tet_mesh.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/render/scene.hpp"

namespace zs::bench {

inline constexpr double kRotYDeg = 30;
inline constexpr double kRotXDeg = 20;
inline constexpr const char* kTransferFunction = "default";

// The mesh must outlive the scene (the scene points to it).
Scene bench_scene(const TetMesh& mesh);
Camera bench_camera(const Scene& scene, int size);
// One line for the report context, with the equivalent CLI flags.
std::string bench_view_description();

}  // namespace zs::bench
