#pragma once
// The explicit right-hand side of paper Eq. 3 along one direction, for one bundle of line
// segments (line_bundles.hpp): second-order central differences of the Eq. 1 flux and the JST
// dissipation in flux form,
//   R += (F_{q+1} - F_{q-1}) / 2 - (d_{q+1/2} - d_{q-1/2})      on the segment's interior nodes,
// with the state extrapolated linearly into two ghost nodes beyond each end of a non-periodic
// segment (face or slot wall; that turns the third difference at the first face into a second
// difference) and wrapped in a periodic one. The pass of the first direction also writes the time
// terms and the GCL term on every node of its segments (R = time terms + ...), so no separate
// time-term pass reads the state. Formulas: euler_kernels.hpp.
#include <cstddef>

#include "fluid_node/core/euler_kernels.hpp"
#include "fluid_node/core/line_bundles.hpp"
#include "fluid_node/core/metrics.hpp"

namespace aero::fluid {

struct FluxDifferenceArgs {
  std::size_t stride = 1;     ///< node-index distance along the line
  int nd = 0;                 ///< nodes along the direction (periodic wrap)
  const double* U = nullptr;  ///< U^p, 5 per node
  DirectionMetrics m{};       ///< metrics of the direction
  double gamma = 1.4, k2 = 0.5, k4 = 1.0 / 32.0;
  double* R = nullptr;  ///< 5 per node: written (time_terms) or added to
  // The first pass: R = time terms (paper Eq. 3) - U^p GCL + this direction's flux difference.
  bool time_terms = false;
  const double* Un = nullptr;
  const double* Unm1 = nullptr;
  const double* jinv = nullptr;
  const double* gcl = nullptr;
  kernels::TimeCoefficients ct{};
};

/// Scratch packs that flux_difference needs for a segment of m nodes.
[[nodiscard]] std::size_t flux_difference_packs(int m);

/// One bundle; `work` holds flux_difference_packs(segment length) packs.
void flux_difference(const FluxDifferenceArgs& a, const LineBundle& b, LanePack* work);

}  // namespace aero::fluid
