#pragma once
// Partition-of-unity thin-plate-spline interpolation: a localised interpolant for interface
// meshes too large for the dense thin-plate spline (thin_plate_spline.hpp), whose n x n
// factorization and n x m interpolation matrix grow with the product of the mesh sizes.
//
// Method (Babuska & Melenk, "The partition of unity method", Int. J. Numer. Meth. Eng. 40, 1997;
// for RBF interpolation: Wendland, "Fast evaluation of radial basis functions: methods based on
// partition of unity", in Approximation Theory X, 2002, and "Scattered Data Approximation",
// 2005, section 15.4; the same construction as preCICE's partition-of-unity RBF mapping):
// the plane is covered by overlapping discs (patches) Omega_p = {|x - c_p| < delta_p}. On each
// patch a thin-plate spline s_p with its linear polynomial interpolates the source values of
// the patch's own source points; the patches are blended with Shepard weights (Shepard, "A
// two-dimensional interpolation function for irregularly-spaced data", Proc. ACM National
// Conference, 1968) built from the Wendland C2 function (Wendland, "Piecewise polynomial,
// positive definite and compactly supported radial functions of minimal degree", Adv. Comput.
// Math. 4, 1995: psi_{3,1}):
//   s(x) = sum_p w_p(x) s_p(x),   w_p(x) = psi(|x - c_p| / delta_p) / sum_q psi(|x - c_q| / delta_q),
//   psi(r) = (1 - r)^4 (4 r + 1) for r < 1, 0 otherwise            (C2, support [0, 1)).
// Properties, all exact up to round-off (tested):
//   - interpolation: every s_p with x_i in its patch has s_p(x_i) = f_i, and sum_p w_p = 1,
//     so s(x_i) = f_i;
//   - linear reproduction: every s_p reproduces linear fields (the TPS's polynomial part), hence
//     s does: rigid translations and rotations of a plane surface are mapped exactly, and the
//     interpolation matrix H (s(targets) = H f) has H 1 = 1 and H x = x, which makes the
//     transposed (conservative) transfer H^T conserve total force and moment;
//   - locality: row t of H is nonzero only at the source points of the patches covering target
//     t, so H is sparse (about 100 entries a row for the default patch size) and formed once.
// Error: |f - s| <= max_p |f - s_p| on the patches covering x (the weights are a convex
// combination); each s_p is a TPS on about `points_per_patch` points over a disc of a few mesh
// spacings, converging like h^2 for smooth f (measured: tests/coupler/test_partition_of_unity.cpp).
//
// Patches (this implementation): patch centres are source points chosen greedily, in index
// order, so that every source point lies within H of a centre (no two centres closer than H);
// delta = hbar sqrt(N_p / pi) with hbar the mean nearest-neighbour distance of the source points
// and N_p = points_per_patch, so that a patch holds about N_p points of a uniform mesh; H =
// delta / 1.5, so every source point lies inside a patch at r <= 2/3 (weight > 0). A patch that
// holds fewer than min_points_per_patch source points (an edge or a sparse region) is enlarged
// to its min_points_per_patch nearest source points. A target point inside no patch is refused.
//
// Coordinates: the scaled in-plane (xi, eta) [-] of PlanarFrame::to_plane; each patch's TPS is
// built on its own coordinates (x - c_p) / delta_p (the TPS with its linear part is invariant
// to the shift and the scale, which keep its small systems well conditioned).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>

namespace aero::coupler {

/// Wendland's psi_{3,1}(r) = (1 - r)^4 (4 r + 1) on [0, 1), 0 beyond (Wendland 1995).
inline double wendland_c2(double r) {
  if (r >= 1.0) return 0.0;
  const double a = 1.0 - r, a2 = a * a;
  return a2 * a2 * (4.0 * r + 1.0);
}

struct PartitionOfUnityOptions {
  int points_per_patch = 40;      ///< N_p: a patch is sized to hold about this many source points [-]
  int min_points_per_patch = 10;  ///< a patch with fewer source points is enlarged to this many [-]
};

/// Figures of a built partition-of-unity interpolant (for the log and the benchmark).
struct PartitionOfUnityStats {
  Eigen::Index patches = 0;
  double mean_points_per_patch = 0.0;  ///< source points a patch, mean [-]
  Eigen::Index max_points_per_patch = 0;
  Eigen::Index enlarged_patches = 0;  ///< patches enlarged to min_points_per_patch points
  double patch_radius = 0.0;          ///< delta, in the in-plane coordinates [-]
  double mean_patches_per_target = 0.0;
  Eigen::Index nonzeros = 0;  ///< entries of H
  std::size_t bytes = 0;      ///< storage of H [B]
};

/// The sparse interpolation matrix H (m x n) from n source points to m target points, formed
/// once; a consistent map is H f, a conservative one H^T g.
class PartitionOfUnityInterpolation {
 public:
  /// sources (n x 2), targets (m x 2): in-plane coordinates. Throws std::invalid_argument when
  /// there are fewer than 3 source points, a coordinate is not finite, two source points
  /// coincide (naming both), the options are out of range, the source points of a patch are
  /// collinear (naming the patch's centre point), or a target point lies inside no patch (naming
  /// it and its distance to the nearest source point).
  PartitionOfUnityInterpolation(const Eigen::MatrixX2d& sources, const Eigen::MatrixX2d& targets,
                                const PartitionOfUnityOptions& options = {});

  [[nodiscard]] Eigen::Index source_size() const { return h_.cols(); }
  [[nodiscard]] Eigen::Index target_size() const { return h_.rows(); }
  [[nodiscard]] const PartitionOfUnityStats& stats() const { return stats_; }
  /// H, row-major (m x n).
  [[nodiscard]] const Eigen::SparseMatrix<double, Eigen::RowMajor>& matrix() const { return h_; }

  /// H f: values (n x k) at the sources -> (m x k) at the targets.
  [[nodiscard]] Eigen::MatrixXd apply(const Eigen::MatrixXd& f) const;
  /// H^T g: values (m x k) at the targets -> (n x k) at the sources (conservative transfer).
  [[nodiscard]] Eigen::MatrixXd apply_transpose(const Eigen::MatrixXd& g) const;

 private:
  Eigen::SparseMatrix<double, Eigen::RowMajor> h_;
  PartitionOfUnityStats stats_;
};

}  // namespace aero::coupler
