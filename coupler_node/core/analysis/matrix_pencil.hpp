#pragma once
// The matrix pencil method: a time history as a sum of damped exponentials
// (Hua & Sarkar, "Matrix pencil method for estimating parameters of exponentially
// damped/undamped sinusoids in noise", IEEE Trans. Acoust. Speech Signal Process. 38(5), 1990;
// the SVD form of Sarkar & Pereira, IEEE Antennas Propag. Mag. 37(1), 1995).
//
// Model, samples y_k = y(t_0 + k dt), k = 0..N-1:
//   y_k = sum_{i=1}^{M} R_i z_i^k,   z_i = exp(s_i dt),   s_i = sigma_i + j omega_i
// sigma_i the growth rate [1/s] (> 0 grows, < 0 decays), omega_i = 2 pi f_i [rad/s].
// Steps, with the pencil parameter L (N/3 <= L <= N/2 is best against noise, Hua & Sarkar):
//   1. Hankel matrix Y ((N-L) x (L+1)), Y_ab = y_{a+b}.
//   2. SVD Y = U S V^T; the model order M is the number of singular values above
//      threshold * s_max (or given); V' = first M right singular vectors.
//   3. V1 = V' without its last row, V2 = V' without its first row; z_i are the eigenvalues of
//      pinv(V1) V2 (shift invariance of the signal subspace).
//   4. R_i from the least-squares Vandermonde fit y_k = sum R_i z_i^k.
// For a real signal the z_i come in conjugate pairs; each pair is returned once as a real mode
//   y(t) = a e^{sigma t} cos(omega t + phi)  with  a = 2 |R|, phi = arg R  (t from t_0),
// and a real z_i as a non-oscillating mode (f = 0, a = R, signed).
#include <vector>

namespace aero::coupler {

struct ExponentialMode {
  double growth_rate_per_s = 0.0;  ///< sigma [1/s]
  double frequency_Hz = 0.0;       ///< f = omega / (2 pi) >= 0 [Hz]
  double amplitude = 0.0;          ///< a at t_0 [units of the signal]
  double phase_rad = 0.0;          ///< phi [rad]
  double damping_ratio = 0.0;      ///< zeta = -sigma / sqrt(sigma^2 + omega^2) [-]
};

struct MatrixPencilOptions {
  int model_order = 0;                     ///< M (complex exponentials); 0: from the threshold
  double singular_value_threshold = 1e-3;  ///< relative cut for the automatic order [-]
  double pencil_fraction = 1.0 / 3.0;      ///< L = round(fraction N), within [N/3, N/2] best
};

/// Modes of uniformly sampled data, sorted by decreasing amplitude. Throws std::invalid_argument
/// for fewer than 8 samples, non-finite samples, dt_s <= 0, or an order above what L allows.
[[nodiscard]] std::vector<ExponentialMode> matrix_pencil(const std::vector<double>& samples,
                                                         double dt_s,
                                                         const MatrixPencilOptions& options = {});

/// The same over the window t_start_s <= t <= t_end_s of a time history (t_s strictly
/// increasing and uniform to 1e-6 relative, else std::invalid_argument naming the sample).
/// Amplitudes and phases refer to the first sample of the window.
[[nodiscard]] std::vector<ExponentialMode> matrix_pencil_window(
    const std::vector<double>& t_s, const std::vector<double>& y, double t_start_s,
    double t_end_s, const MatrixPencilOptions& options = {});

/// The oscillating mode (f > 0) of largest amplitude at the end of a window of length window_s
/// after t_0, a e^{sigma window_s} (window_s = 0: at t_0), among the modes whose amplitude at t_0
/// is at least 1 % of the largest (so that a spurious mode of the fit, tiny at t_0 with a large
/// sigma, never leads). Near the flutter onset a strongly damped mode can start larger than the
/// growing one and still be gone by the end of the window: the mode that the response becomes
/// is the one that is largest at the end. Throws std::runtime_error if there is none.
[[nodiscard]] ExponentialMode dominant_oscillation(const std::vector<ExponentialMode>& modes, double window_s = 0.0);

}  // namespace aero::coupler
