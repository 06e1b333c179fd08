#pragma once
// The in-plane coordinates of a 2-D-ish interface surface, for the thin-plate spline.
//
// Choice (docs/coupling.md): the wing is a thin plate lying near z = 0, so its interface meshes
// are surfaces that are nearly plane. The thin-plate spline is built on in-plane coordinates
// (xi, eta) of the plane fitted through the source points by principal component analysis: the
// origin is the centroid c, the axes e1, e2 are the first two right singular vectors of the
// centred coordinates X - c (Pearson 1901; any linear-algebra text). For the undeformed wing at
// z = 0 the plane is z = 0 and (xi, eta) are (x, y) up to a rotation and a scale; the TPS
// interpolant (radial kernel plus linear polynomial) is invariant to both, so the result equals
// that of TPS on (x, y). The coordinates are scaled by the in-plane radius of the point set so
// that they are O(1) (conditioning of the polynomial block).
//
//   xi  = e1 . (x - c) / s,    eta = e2 . (x - c) / s,    s = max_i |(x_i - c) projected| [m]
#include <Eigen/Core>
#include <string_view>

#include "coupler_node/core/mapping/interface_points.hpp"

namespace aero::coupler {

struct PlanarFrame {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();                      ///< centroid c [m], global frame
  Eigen::Matrix<double, 3, 2> axes = Eigen::Matrix<double, 3, 2>::Zero();  ///< e1, e2 (unit)
  double scale_m = 1.0;                                                    ///< s: largest in-plane distance from c [m]
  double out_of_plane_rms_m = 0.0;                                         ///< RMS distance of the points from the fitted plane [m]
  double in_plane_aspect = 0.0;                                            ///< sigma_2 / sigma_1 of the centred points [-] (0: collinear)

  /// Scaled in-plane coordinates (xi, eta) [-] of points given in the global frame [m].
  [[nodiscard]] Eigen::MatrixX2d to_plane(const PointMatrix& points) const;
};

/// Fits the plane through the points. Throws std::invalid_argument naming the mesh when there are
/// fewer than 3 points, a coordinate is not finite, or the points are (nearly) collinear, i.e.
/// sigma_2 / sigma_1 < 1e-8, since then a linear polynomial in (xi, eta) is not determined.
[[nodiscard]] PlanarFrame fit_planar_frame(const PointMatrix& points, std::string_view mesh_name);

}  // namespace aero::coupler
