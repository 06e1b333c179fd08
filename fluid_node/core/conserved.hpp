#pragma once
// Conserved variables of the Euler equations and the point-wise gas relations (perfect gas).
// Non-dimensional (paper section 2.1): density by rho_inf, velocity by U_inf, length by the root
// chord c_r, time by c_r / U_inf, pressure and energy per volume by rho_inf U_inf^2. Hence the
// free stream has rho = 1, |u| = 1, p = 1 / (gamma M^2), a = 1 / M.
#include <cmath>

namespace aero::fluid {

/// Index of a conserved component in the array of 5 stored per point: U = [rho, rho u, rho v, rho w, rho E].
enum Cons : int { kRho = 0,
                  kMomX = 1,
                  kMomY = 2,
                  kMomZ = 3,
                  kEnergy = 4 };
inline constexpr int kNumCons = 5;

/// Primitive variables of one point.
struct Primitive {
  double rho, u, v, w, p;
};

/// p = (gamma - 1) (rho E - |rho u|^2 / (2 rho)) from the conserved variables and 1/rho (the one
/// pressure formula of the fluid: the solver's kernels, the boundary conditions and the forces).
inline double pressure(double rho_inv, double mx, double my, double mz, double rho_e, double gamma) {
  return (gamma - 1.0) * (rho_e - 0.5 * (mx * mx + my * my + mz * mz) * rho_inv);
}
inline double pressure(const double* U, double gamma) {
  return pressure(1.0 / U[kRho], U[kMomX], U[kMomY], U[kMomZ], U[kEnergy], gamma);
}

inline Primitive to_primitive(const double* U, double gamma) {
  const double r = U[kRho];
  return {r, U[kMomX] / r, U[kMomY] / r, U[kMomZ] / r, pressure(U, gamma)};
}

inline void to_conserved(const Primitive& q, double gamma, double* U) {
  U[kRho] = q.rho;
  U[kMomX] = q.rho * q.u;
  U[kMomY] = q.rho * q.v;
  U[kMomZ] = q.rho * q.w;
  U[kEnergy] = q.p / (gamma - 1.0) + 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
}

/// Free stream at Mach M, angle of attack alpha [rad] in the x-z plane: rho = 1, u = (cos a, 0, sin a).
inline Primitive free_stream(double mach, double alpha_rad, double gamma) {
  return {1.0, std::cos(alpha_rad), 0.0, std::sin(alpha_rad), 1.0 / (gamma * mach * mach)};
}

}  // namespace aero::fluid
