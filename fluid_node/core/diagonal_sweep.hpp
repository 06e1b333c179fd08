#pragma once
// One factor of the diagonalised implicit operator (Pulliam & Chaussee, J. Comput. Phys. 39,
// 1981), solved along the lines of one direction for one bundle of line segments:
//   [I + h J delta(A_hat .) - c h J D] dU = rhs   with   A_hat = T Lambda T^-1
// becomes T [I + h J delta(Lambda .) - c h J D] T^-1 dU = rhs: at each node the right-hand side is
// transformed to characteristic amplitudes (T^-1, euler_kernels.hpp), three scalar pentadiagonal
// systems are solved along the line (lambda0 with five right-hand sides, lambda0 +- a|grad xi|/J
// with one each), and the result is transformed back with T at the node. The pentadiagonal
// bands come from the central difference of Lambda and the JST dissipation linearised with
// frozen coefficients, times c = implicit_dissipation. Boundary-condition nodes (h J = 0) and the
// ends of a non-periodic segment are identity rows with a zero right-hand side; in a periodic segment the
// wrap-around entries are dropped (lagged).
//
// The three systems share their a, c, e bands and are eliminated together in one forward pass;
// all lanes of the bundle are solved at once (SIMD across lines).
#include <cstddef>

#include "fluid_node/core/line_bundles.hpp"
#include "fluid_node/core/metrics.hpp"

namespace aero::fluid {

struct DiagonalSweepArgs {
  std::size_t stride = 1;      ///< node-index distance along the line
  const double* U = nullptr;   ///< U^p, 5 per node (the linearisation state)
  DirectionMetrics m{};        ///< metrics of the direction
  const double* hJ = nullptr;  ///< row scale h J per node, 0 on boundary-condition nodes
  double gamma = 1.4, k2 = 0.5, k4 = 1.0 / 32.0, implicit_dissipation = 2.0;
  double* R = nullptr;  ///< 5 per node: the right-hand side in, dU after this factor out
};

/// Scratch packs that diagonal_sweep needs for a segment of m nodes.
[[nodiscard]] std::size_t diagonal_sweep_packs(int m);

/// One bundle; `work` holds diagonal_sweep_packs(segment length) packs.
void diagonal_sweep(const DiagonalSweepArgs& a, const LineBundle& b, LanePack* work);

}  // namespace aero::fluid
