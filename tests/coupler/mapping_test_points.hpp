#pragma once
// Point sets and checks shared by the mapping tests (test_thin_plate_spline, test_interface_mapping,
// test_partition_of_unity).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>

#include "coupler_node/core/mapping/interface_points.hpp"
#include "common/geometry/wing_planform.hpp"

namespace aero::coupler::test {

/// n points uniformly at random in [lo, hi]^2.
inline Eigen::MatrixX2d random_points(int n, unsigned seed, double lo = 0.0, double hi = 1.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::MatrixX2d p(n, 2);
  for (int i = 0; i < n; ++i) p.row(i) << u(gen), u(gen);
  return p;
}

/// The n x n uniform grid on [0, 1]^2.
inline Eigen::MatrixX2d grid_points(int n) {
  Eigen::MatrixX2d p(n * n, 2);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) p.row(j * n + i) << i / double(n - 1), j / double(n - 1);
  }
  return p;
}

/// The wing-surface points of the case planform (common/geometry), z = 0 [m].
inline PointMatrix wing(int nc, int ns, double chord_clustering) {
  const auto pts = geometry::wing_surface_points(geometry::CroppedDeltaPlanform{},
                                                 geometry::SurfaceDistribution{nc, ns, chord_clustering, 0.5});
  PointMatrix p(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) p.row(static_cast<Eigen::Index>(i)) << pts[i].x_m, pts[i].y_m, 0.0;
  return p;
}

/// The conservative transfer F_s = H^T F_f of a mapping with H 1 = 1, H x = x keeps the total
/// force and the moments of the z-forces about the origin (M_x = sum y F_z, M_y = -sum x F_z) to
/// 1e-12 relative.
inline void expect_force_and_moment_conserved(const PointMatrix& structure, const PointMatrix& fluid,
                                              const Eigen::MatrixXd& ff, const Eigen::MatrixXd& fs) {
  const Eigen::Vector3d total_f = ff.colwise().sum(), total_s = fs.colwise().sum();
  EXPECT_LT((total_s - total_f).norm(), 1e-12 * total_f.norm());
  const double mx_f = fluid.col(1).dot(ff.col(2)), mx_s = structure.col(1).dot(fs.col(2));
  const double my_f = fluid.col(0).dot(ff.col(2)), my_s = structure.col(0).dot(fs.col(2));
  EXPECT_LT(std::abs(mx_s - mx_f), 1e-12 * std::abs(mx_f));
  EXPECT_LT(std::abs(my_s - my_f), 1e-12 * std::abs(my_f));
}

}  // namespace aero::coupler::test
