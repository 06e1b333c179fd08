#include "coupler_node/core/acceleration/qr_filter.hpp"

#include <cmath>

namespace aero::coupler {

FilteredQr qr_filter(const Eigen::MatrixXd& v, double epsilon) {
  const Eigen::Index n = v.rows(), c = v.cols();
  FilteredQr out;
  out.q.resize(n, c);
  out.r.setZero(c, c);
  Eigen::Index m = 0;
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < c; ++i) {
    w = v.col(i);
    const double norm_v = w.norm();
    Eigen::VectorXd rcol = Eigen::VectorXd::Zero(m);
    // Modified Gram-Schmidt, done twice (Kahan's "twice is enough": Parlett, The Symmetric
    // Eigenvalue Problem, 1980),
    // so that the test below sees the true remainder even for nearly dependent columns.
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index j = 0; j < m; ++j) {
        const double h = out.q.col(j).dot(w);
        w -= h * out.q.col(j);
        rcol(j) += h;
      }
    }
    const double rii = w.norm();
    if (!(norm_v > 0.0) || !(rii >= epsilon * norm_v)) continue;  // filtered out
    out.q.col(m) = w / rii;
    out.r.col(m).head(m) = rcol;
    out.r(m, m) = rii;
    out.kept.push_back(static_cast<int>(i));
    ++m;
  }
  out.q.conservativeResize(n, m);
  out.r.conservativeResize(m, m);
  return out;
}

}  // namespace aero::coupler
