#pragma once
// Metrics of the curvilinear transformation x(xi, eta, zeta, t), 14 values per node:
//   xi_hat  = (xi_x, xi_y, xi_z) / J,  eta_hat, zeta_hat      (contravariant area vectors)
//   1/J                                                       (cell volume)
//   xi_t / J, eta_t / J, zeta_t / J                           (time metrics; 0 on a fixed grid)
//   gcl = (xi_t/J)_xi + (eta_t/J)_eta + (zeta_t/J)_zeta        (paper Eq. 3 and 5)
//
// Spatial metrics use the symmetric conservative form of Thomas & Lombard (AIAA J. 17(10), 1979;
// also Pulliam & Steger 1980), e.g.
//   xi_x / J = (y_eta z)_zeta - (y_zeta z)_eta,   eta_x / J = (y_zeta z)_xi - (y_xi z)_zeta, ...
// with the SAME second-order central difference operators as the fluxes, so that
//   (xi_x/J)_xi + (eta_x/J)_eta + (zeta_x/J)_zeta = 0
// holds discretely (the difference operators commute) and a uniform stream is preserved to round-off
// on any grid. Coordinates are extended by two ghost layers (periodic images, or linear
// extrapolation, which makes the central difference at a face one-sided). The area vectors are
// differenced straight across the wing slot (an operator that changes between cut and uncut
// columns does not commute and breaks the identity next to the planform edges); the slot normal
// zeta_hat contains no zeta difference and is exactly the face normal. 1/J on the slot faces is
// one-sided (those are wall nodes).
//
// Grid motion (fluid issue part 2) enters through grid velocities x_t (3 per node): the time
// metrics are xi_t/J = -(x_t . xi_hat), and the GCL term is differenced with the same operators.
#include <cstddef>
#include <vector>

#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

enum MetricComp : int {
  kXiX = 0,
  kXiY,
  kXiZ,  ///< xi_hat = grad(xi)/J   (direction d starts at 3 d)
  kEtaX,
  kEtaY,
  kEtaZ,
  kZetaX,
  kZetaY,
  kZetaZ,
  kJinv,  ///< 1/J [root chord^3 per unit computational volume]
  kXiT,
  kEtaT,
  kZetaT,  ///< xi_t/J, eta_t/J, zeta_t/J (direction d at kXiT + d)
  kGcl,    ///< sum_d (xi^d_t / J)_{xi^d}
  kNumMetric
};

/// The metrics of one direction d, each an array over the nodes: grad(xi^d)/J and xi^d_t/J.
struct DirectionMetrics {
  const double* x;
  const double* y;
  const double* z;
  const double* t;
};

/// The metric values of one node (a view: m[c] is component c).
struct NodeMetrics {
  const double* p;
  std::size_t np;
  double operator[](int c) const { return p[static_cast<std::size_t>(c) * np]; }
};

/// Stored component by component (component c of node p at m[c * points + p]), so that a line pass
/// of direction d reads only the four arrays of d (and the lanes of a bundle, neighbouring nodes,
/// are contiguous in each).
struct Metrics {
  std::size_t points = 0;
  /// kNumMetric * points (component-major; named `by_component`, not `m`, so that code written for
  /// the former node-major record does not compile against it silently).
  std::vector<double> by_component;
  [[nodiscard]] const double* component(int c) const { return by_component.data() + static_cast<std::size_t>(c) * points; }
  [[nodiscard]] double* component(int c) { return by_component.data() + static_cast<std::size_t>(c) * points; }
  [[nodiscard]] NodeMetrics at(std::size_t node) const { return {by_component.data() + node, points}; }
  [[nodiscard]] DirectionMetrics direction(int d) const {
    return {component(3 * d), component(3 * d + 1), component(3 * d + 2), component(kXiT + d)};
  }
};

/// Scratch buffers of the metric computation, allocated once per grid size.
struct MetricWorkspace {
  std::vector<double> ext;     ///< coordinates with 2 ghost layers, component by component (x of all nodes, then y, then z)
  std::vector<double> p1, p2;  ///< unused since the products are formed on the fly (kept empty)
};

/// Computes the metrics of `grid`. `grid_velocity` (3 per node, [root chords per unit time]) may
/// be empty for a fixed grid. Throws std::runtime_error naming the node when 1/J <= 0.
void compute_metrics(const StructuredGrid& grid, const std::vector<double>& grid_velocity, Metrics& out,
                     MetricWorkspace& ws);

}  // namespace aero::fluid
