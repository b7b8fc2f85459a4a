#include "zsweep/render/render_options.hpp"

#include <stdexcept>

namespace zs {

Algorithm parse_algorithm(const std::string& name) {
  if (name == "original") return Algorithm::Original;
  if (name == "tiled") return Algorithm::Tiled;
  throw std::invalid_argument("unknown algorithm '" + name + "' (valid: original, tiled)");
}

Culling parse_culling(const std::string& name) {
  if (name == "bins") return Culling::Bins;
  if (name == "octree") return Culling::Octree;
  throw std::invalid_argument("unknown culling '" + name + "' (valid: bins, octree)");
}

std::string algorithm_name(Algorithm a) { return a == Algorithm::Original ? "original" : "tiled"; }
std::string culling_name(Culling c) { return c == Culling::Bins ? "bins" : "octree"; }

}  // namespace zs
