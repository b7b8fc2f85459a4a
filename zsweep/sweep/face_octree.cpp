#include "zsweep/sweep/face_octree.hpp"

#include <algorithm>
#include <cmath>

namespace zs {
namespace {

struct Builder {
  const TetMesh& mesh;
  const MeshTopology& topo;
  const std::vector<Bounds>& face_box;
  int leaf_vertices, max_depth;
  FaceOctree& tree;
  std::vector<std::vector<std::uint32_t>> leaf_lists;

  static bool meets(const Bounds& a, const Bounds& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
  }

  void split(const Bounds& box, std::vector<std::uint32_t>& verts, std::vector<std::uint32_t>& faces, int depth) {
    tree.depth = std::max(tree.depth, depth);
    if (static_cast<int>(verts.size()) <= leaf_vertices || depth >= max_depth) {
      tree.leaf_box.push_back(box);
      leaf_lists.push_back(std::move(faces));
      return;
    }
    const Vec3 c = box.centre();
    for (int octant = 0; octant < 8; ++octant) {
      Bounds child;
      child.lo = {octant & 1 ? c.x : box.lo.x, octant & 2 ? c.y : box.lo.y, octant & 4 ? c.z : box.lo.z};
      child.hi = {octant & 1 ? box.hi.x : c.x, octant & 2 ? box.hi.y : c.y, octant & 4 ? box.hi.z : c.z};
      // Half-open ownership of vertices (so each lives in one leaf); closed test for faces.
      std::vector<std::uint32_t> cv, cf;
      for (std::uint32_t v : verts) {
        const Vec3& p = mesh.points[v];
        const bool in = ((octant & 1) ? p.x >= c.x : p.x < c.x) && ((octant & 2) ? p.y >= c.y : p.y < c.y) &&
                        ((octant & 4) ? p.z >= c.z : p.z < c.z);
        if (in) cv.push_back(v);
      }
      for (std::uint32_t f : faces)
        if (meets(face_box[f], child)) cf.push_back(f);
      split(child, cv, cf, depth + 1);
    }
    verts.clear();
    verts.shrink_to_fit();
    faces.clear();
    faces.shrink_to_fit();
  }
};

}  // namespace

FaceOctree build_face_octree(const TetMesh& mesh, const MeshTopology& topo, int leaf_vertices, int max_depth) {
  FaceOctree tree;
  std::vector<Bounds> face_box(topo.face_count());
  for (std::size_t f = 0; f < face_box.size(); ++f)
    for (VertexId v : topo.faces[f]) face_box[f].extend(mesh.points[v]);
  std::vector<std::uint32_t> verts(mesh.vertex_count()), faces(topo.face_count());
  for (std::uint32_t i = 0; i < verts.size(); ++i) verts[i] = i;
  for (std::uint32_t i = 0; i < faces.size(); ++i) faces[i] = i;
  Builder b{mesh, topo, face_box, leaf_vertices, max_depth, tree, {}};
  b.split(mesh_bounds(mesh), verts, faces, 0);
  tree.leaf_faces.offsets.assign(1, 0);
  for (auto& l : b.leaf_lists) {
    tree.leaf_faces.items.insert(tree.leaf_faces.items.end(), l.begin(), l.end());
    tree.leaf_faces.offsets.push_back(tree.leaf_faces.items.size());
  }
  return tree;
}

std::vector<PixelRect> project_leaves(const FaceOctree& tree, const Camera& camera) {
  std::vector<PixelRect> out(tree.leaf_count());
  // Rounding in the corner projections must never drop a covered pixel centre: pad slightly.
  constexpr double kPad = 1e-3;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Bounds& b = tree.leaf_box[i];
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Vec3 p = camera.to_screen({k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z});
      x0 = std::min(x0, p.x); x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y); y1 = std::max(y1, p.y);
    }
    const double lim = 1 << 24;
    out[i] = {static_cast<int>(std::ceil(std::clamp(x0 - kPad - 0.5, -lim, lim))),
              static_cast<int>(std::ceil(std::clamp(y0 - kPad - 0.5, -lim, lim))),
              static_cast<int>(std::floor(std::clamp(x1 + kPad - 0.5, -lim, lim))) + 1,
              static_cast<int>(std::floor(std::clamp(y1 + kPad - 0.5, -lim, lim))) + 1};
  }
  return out;
}

}  // namespace zs
