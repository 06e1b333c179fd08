#pragma once
// Acceleration of the global subiteration (fixed-point iteration x = S(F(x)) on the interface
// displacement; F the fluid, S the structure). The coupler sends x_k, receives x~_k = S(F(x_k)),
// and an acceleration gives the next input x_{k+1} from the pair (x_k, x~_k).
//
// Call order, for each time step:
//   begin_step();                              // before the first subiteration of the step
//   for k = 0, 1, ...:  x_{k+1} = next(x_k, x~_k);   // after each subiteration's x~_k
//   end_step();                                // once the step is committed
// x_0 comes from the Predictor. Vectors hold all interface entries of all points in one fixed
// order (e.g. (u_x, u_y, u_z, theta_x, theta_y, theta_z) per point: [m] and [rad]); the size
// is fixed for the life of the object.
#include <Eigen/Core>
#include <string>

namespace aero::coupler {

class Acceleration {
 public:
  virtual ~Acceleration() = default;
  virtual void begin_step() = 0;
  /// The next input x_{k+1} from x_k and x~_k (same size). Throws std::invalid_argument on a
  /// size mismatch.
  [[nodiscard]] virtual Eigen::VectorXd next(const Eigen::VectorXd& x,
                                             const Eigen::VectorXd& x_tilde) = 0;
  virtual void end_step() = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace aero::coupler
