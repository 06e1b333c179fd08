#pragma once
// Cropped delta wing planform and the wing-surface point distribution shared by the fluid grid
// generator and the structural mesher, so that the "matched" structural mesh (paper section 3:
// 3600 shell elements whose nodes coincide with the fluid surface points) stays matched.
//
// Frame (global, docs/protocol.md): x streamwise, y spanwise from the root, z normal;
// the undeformed wing lies in z = 0 with its root leading edge at the origin. All lengths [m].
#include <vector>

namespace aero::geometry {

/// Cropped delta planform: straight leading and trailing edges, streamwise tip.
struct CroppedDeltaPlanform {
  double root_chord_m = 0.381;  ///< root chord [m] (15 in, case file working value)
  double semispan_m = 0.2286;   ///< semispan [m] (9 in)
  double le_sweep_deg = 47.8;   ///< leading-edge sweep [deg], positive sweeps aft
  double te_sweep_deg = -8.7;   ///< trailing-edge sweep [deg], negative sweeps forward

  /// Leading-edge x at span station y [m]:  x_LE = y tan(Lambda_LE).
  [[nodiscard]] double x_le(double y_m) const;
  /// Trailing-edge x at span station y [m]: x_TE = c_r + y tan(Lambda_TE).
  [[nodiscard]] double x_te(double y_m) const;
  /// Local chord [m]: c(y) = x_TE - x_LE.
  [[nodiscard]] double chord(double y_m) const { return x_te(y_m) - x_le(y_m); }
  [[nodiscard]] double tip_chord_m() const { return chord(semispan_m); }
  /// Throws std::invalid_argument with a message naming the offending value when the planform
  /// is not a valid cropped delta (non-positive lengths, or a tip chord <= 0).
  void validate() const;
};

/// How points are distributed over the wing: n_chord points from leading to trailing edge at
/// every span station, n_span points from root to tip. Element counts: (n_chord-1)(n_span-1).
///
/// Chordwise fraction s_i in [0, 1] (i = 0..n_chord-1), clustered at both edges:
///   s_i = (1 - c) t_i + c (1 - cos(pi t_i)) / 2,          t_i = i / (n_chord - 1)
/// Spanwise fraction e_j in [0, 1] (j = 0..n_span-1), clustered toward the tip:
///   e_j = (1 - c) t_j + c sin(pi t_j / 2),                t_j = j / (n_span - 1)
/// with c = chord_clustering or span_clustering in [0, 1] (0 uniform, 1 full cosine/sine).
struct SurfaceDistribution {
  int n_chord = 61;
  int n_span = 61;
  double chord_clustering = 0.5;
  double span_clustering = 0.5;

  [[nodiscard]] std::vector<double> chord_fractions() const;
  [[nodiscard]] std::vector<double> span_fractions() const;
  /// Throws std::invalid_argument when counts < 2 or clustering outside [0, 1].
  void validate() const;
};

/// A wing-surface point: its structured indices and its undeformed position [m].
struct SurfacePoint {
  int i_chord;
  int j_span;
  double x_m;
  double y_m;
};

/// The wing-surface points, ordered j-major: index = j * n_chord + i. Point (i, j) lies at
///   y = e_j b,  x = x_LE(y) + s_i c(y)
/// (b the semispan), so chordwise grid lines are sheared to follow both edges.
[[nodiscard]] std::vector<SurfacePoint> wing_surface_points(const CroppedDeltaPlanform& planform,
                                                            const SurfaceDistribution& dist);

}  // namespace aero::geometry
