#include "zsweep/mesh/tet_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace zs {

MeshCheck check_mesh(const TetMesh& mesh) {
  MeshCheck out;
  const std::size_t n = mesh.points.size();
  if (mesh.scalars.size() != n) {
    out.error = "scalar count " + std::to_string(mesh.scalars.size()) + " differs from vertex count " +
                std::to_string(n);
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      out.error = "vertex " + std::to_string(i) + ": non-finite coordinate";
      return out;
    }
    if (!std::isfinite(mesh.scalars[i])) {
      out.error = "vertex " + std::to_string(i) + ": non-finite scalar";
      return out;
    }
  }
  for (std::size_t c = 0; c < mesh.tets.size(); ++c) {
    const Tet& t = mesh.tets[c];
    for (int k = 0; k < 4; ++k) {
      if (t[k] >= n) {
        out.error = "tet " + std::to_string(c) + ": vertex index " + std::to_string(t[k]) +
                    " out of range (" + std::to_string(n) + " vertices)";
        return out;
      }
      for (int j = 0; j < k; ++j)
        if (t[j] == t[k]) {
          out.error = "tet " + std::to_string(c) + ": vertex " + std::to_string(t[k]) + " repeated";
          return out;
        }
    }
    const double v = signed_volume6(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    if (v == 0) ++out.zero_volume_cells;
    else if (v < 0) ++out.negative_cells;
    else ++out.positive_cells;
  }
  return out;
}

Bounds mesh_bounds(const TetMesh& mesh) {
  Bounds b;
  for (const Vec3& p : mesh.points) b.extend(p);
  return b;
}

ScalarRange scalar_range(const TetMesh& mesh) {
  if (mesh.scalars.empty()) return {};
  auto [lo, hi] = std::minmax_element(mesh.scalars.begin(), mesh.scalars.end());
  return {*lo, *hi};
}

}  // namespace zs
