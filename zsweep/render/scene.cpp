#include "zsweep/render/scene.hpp"

namespace zs {

Scene make_scene(const TetMesh& mesh, const TransferFunction& tf, LengthUnit unit) {
  Scene s;
  s.mesh = &mesh;
  s.range = scalar_range(mesh);
  s.bounds = mesh_bounds(mesh);
  s.tf = bind_to_length(tf, unit, s.bounds.empty() ? 0.0 : length(s.bounds.hi - s.bounds.lo));
  return s;
}

}  // namespace zs
