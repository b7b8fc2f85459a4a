// OpticsSpec: which segment integrator a frame uses, by name ("linear-exact",
// "preintegrated:256", "quadrature:4", ...), and the closed set it is built into.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "zsweep/optics/constant_integrator.hpp"
#include "zsweep/optics/linear_exact_integrator.hpp"
#include "zsweep/optics/preintegrated_integrator.hpp"
#include "zsweep/optics/quadrature_integrator.hpp"
#include "zsweep/optics/taylor_integrator.hpp"

namespace zs {

struct OpticsSpec {
  // The default: exact for linear E and κ (≤ 1e-10 relative per segment, see
  // reports/results/optics.md) and the fastest integrator that is, so images reach the
  // reference to within the geometry's own error.
  enum class Kind { Constant, Taylor, LinearExact, Preintegrated, Quadrature } kind = Kind::LinearExact;
  int parameter = 0;  // taylor: sub-steps; preintegrated: table size; quadrature: points

  // "constant", "taylor[:STEPS]", "linear-exact", "preintegrated[:N]", "quadrature[:N]";
  // throws listing the valid names.
  static OpticsSpec parse(const std::string& text);
  std::string name() const;
};

std::vector<std::string> optics_names();

// One alternative per integrator: the sweep is instantiated per alternative, so the segment
// loop calls the integrator directly, with no virtual dispatch.
using AnyIntegrator =
    std::variant<ConstantIntegrator, TaylorIntegrator, LinearExactIntegrator, PreintegratedIntegrator, QuadratureIntegrator>;

AnyIntegrator make_integrator(const TransferFunction& tf, const OpticsSpec& spec);

}  // namespace zs
