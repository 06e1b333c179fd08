#pragma once
// Interface quasi-Newton with an inverse Jacobian from a least-squares model, IQN-ILS
// (Degroote, Bathe & Vierendeels, "Performance of a new partitioned procedure versus a monolithic
// procedure in fluid-structure interaction", Comput. Struct. 87, 2009).
//
// With r_k = x~_k - x_k and the differences of successive subiterations
//   dr_i = r_{i+1} - r_i,   dx~_i = x~_{i+1} - x~_i,
// collected newest first as the columns of V (residual differences) and W (output differences),
// the next input is
//   c = argmin |V c + r_k|_2,        x_{k+1} = x~_k + W c
// with c from the filtered QR factorization of V (qr_filter.hpp): R c = -Q^T r_k. When there are
// no columns yet, x_{k+1} = x_k + omega_0 r_k (constant relaxation).
//
// Reuse: the columns of the last `reuse_steps` committed time steps are appended (older steps
// after newer ones) to those of the current step (Degroote et al. 2009: IQN-ILS with reuse "q").
// A column removed by the filter is removed for good. For a linear problem of size N, IQN-ILS
// without reuse gives the exact solution at x_{N+1} (it is equivalent to GMRES: Haelterman,
// Degroote, Van Heule & Vierendeels, SIAM J. Numer. Anal. 47, 2009).
#include <deque>
#include <vector>

#include "coupler_node/core/acceleration/acceleration.hpp"

namespace aero::coupler {

struct IqnIlsOptions {
  double initial_omega = 0.5;    ///< relaxation when no columns are known [-]
  int reuse_steps = 2;           ///< past time steps whose columns are reused [-] (0: none)
  double filter_epsilon = 1e-6;  ///< QR2 filter threshold, |R_ii| < eps |v_i| removes v_i [-]
  int max_columns = 100;         ///< at most this many columns in V (oldest dropped) [-]
};

/// The columns IQN-ILS carries from committed steps to the next ones (the reuse of the last
/// reuse_steps steps): per past step, newest step first, its difference columns newest first.
struct IqnReuseColumns {
  std::vector<std::vector<Eigen::VectorXd>> dr;   ///< residual differences dr_i of each past step
  std::vector<std::vector<Eigen::VectorXd>> dxt;  ///< output differences dx~_i of each past step
  Eigen::Index size = -1;                         ///< the vector size seen so far (-1: none yet)
};

class IqnIls final : public Acceleration {
 public:
  explicit IqnIls(const IqnIlsOptions& options = {});
  void begin_step() override;
  [[nodiscard]] Eigen::VectorXd next(const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& x_tilde) override;
  void end_step() override;
  [[nodiscard]] std::string name() const override;

  /// Columns used by the last next() after filtering, and how many the filter removed there.
  [[nodiscard]] int last_columns_used() const { return last_used_; }
  [[nodiscard]] int last_columns_filtered() const { return last_filtered_; }

  /// The state carried between steps (call between end_step() and begin_step()).
  [[nodiscard]] IqnReuseColumns reuse_columns() const;
  /// Restores that state exactly (between steps). Throws std::invalid_argument when the columns
  /// do not fit the options (more past steps than reuse_steps, W and V of different shapes,
  /// vectors of another size).
  void restore_reuse_columns(const IqnReuseColumns& columns);

 private:
  /// The difference columns of one time step, newest first.
  struct StepColumns {
    std::deque<Eigen::VectorXd> dr, dxt;
  };

  IqnIlsOptions options_;
  StepColumns current_;
  std::deque<StepColumns> past_;  ///< newest step first
  bool have_previous_ = false;
  Eigen::VectorXd r_previous_, xt_previous_;
  Eigen::Index size_ = -1;
  int last_used_ = 0, last_filtered_ = 0;
};

}  // namespace aero::coupler
