#pragma once
// Prescribed (forced) motion of the wing surface, for unsteady aerodynamic forces without the
// structure: rigid pitch about a spanwise axis, rigid plunge, or a structural mode shape, each
// with amplitude A and circular frequency omega in non-dimensional time t U_inf / c_r
// (reduced frequency k = omega c_r / (2 U_inf) = omega / 2 with the root chord as length).
// Time history q(t) = A sin(omega t) ("sine"), or A (1 - cos(omega t))^2 / 4 ("smooth_start",
// which leaves the steady flow with zero velocity and zero acceleration, so that no acoustic
// ringing is excited: for order-of-accuracy studies).
//   plunge: d = (0, 0, q) [m]
//   pitch:  q an angle [rad], nose up positive, about x = axis_x [root chords]:
//           d = ((x - x_a)(cos q - 1), 0, -(x - x_a) sin q) [m]
//   mode:   d = q phi(point), phi the mode shape [m per unit modal amplitude], 3 per point.
#include <string>
#include <vector>

#include "common/geometry/wing_planform.hpp"

namespace aero::fluid {

enum class ForcedKind { plunge,
                        pitch,
                        mode };
enum class TimeHistory { sine,
                         smooth_start };

struct ForcedMotion {
  ForcedKind kind = ForcedKind::plunge;
  TimeHistory history = TimeHistory::sine;
  double amplitude = 0.0;          ///< plunge [m], pitch [rad], mode [modal amplitude, -]
  double omega = 0.0;              ///< circular frequency [per unit non-dimensional time c_r / U_inf]
  double axis_x_c = 0.25;          ///< pitch axis position [root chords]
  std::vector<double> mode_shape;  ///< mode: 3 per surface point [m per unit modal amplitude]

  /// q(t) of the time history (t non-dimensional).
  [[nodiscard]] double q(double t) const;
  /// Wing-surface displacement at time t [m], 3 per point, for points (x_m, y_m) of
  /// geometry::wing_surface_points and root chord c_r [m]; written into `out` (resized once).
  void displacement(double t, const std::vector<geometry::SurfacePoint>& pts, double root_chord_m,
                    std::vector<double>& out) const;
};

}  // namespace aero::fluid
