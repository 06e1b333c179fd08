#pragma once
// QR filtering of the quasi-Newton difference matrix V (Haelterman, Bogaers, Scheufele, Uekermann
// & Mehl, "Improving the performance of the partitioned QN-ILS procedure for fluid-structure
// interaction problems: filtering", Comput. Struct. 171, 2016; their "QR2" filter).
//
// The columns v_i of V are orthogonalized in order (newest first) by modified Gram-Schmidt,
//   v_i = sum_{j<i} R_ji q_j + R_ii q_i;
// a column whose new direction is small against its own length,
//   |R_ii| < epsilon |v_i|,
// is nearly a combination of the columns kept before it and is removed (with its W partner).
// The kept columns give the thin factorization V_kept = Q R used for the least-squares problem.
#include <Eigen/Core>
#include <vector>

namespace aero::coupler {

struct FilteredQr {
  std::vector<int> kept;  ///< indices (into V's columns) of the columns kept, in order
  Eigen::MatrixXd q;      ///< N x m orthonormal columns (m = kept.size())
  Eigen::MatrixXd r;      ///< m x m upper triangular, V(:, kept) = Q R
};

/// epsilon in (0, 1): the relative threshold (e.g. 1e-6). A zero column is always removed.
[[nodiscard]] FilteredQr qr_filter(const Eigen::MatrixXd& v, double epsilon);

}  // namespace aero::coupler
