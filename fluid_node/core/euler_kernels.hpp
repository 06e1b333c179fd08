#pragma once
// Point-wise kernels of the Euler solver, each formula of the scheme written once (in the manner
// of AMReX's `_K.H` headers: scalars in, scalars out, no loops and no memory layout). The line
// passes (flux_difference.cpp, diagonal_sweep.cpp) and the row scaling call them inside loops over
// the lanes of a line bundle, where they inline and vectorise across lines.
//
// Metrics are those of metrics.hpp, divided by J: (mx, my, mz) = grad(xi^d)/J, mt = xi^d_t/J.
// Sources: the contravariant flux of paper Eq. 1 (Attar & Gordnier 2005; Pulliam & Steger,
// AIAA J. 18(2), 1980); JST dissipation (Jameson, Schmidt & Turkel, AIAA 81-1259); the
// diagonal form of the implicit operator (Pulliam & Chaussee, J. Comput. Phys. 39, 1981).
#include <cmath>

#include "fluid_node/core/conserved.hpp"

namespace aero::fluid::kernels {

/// Velocity and pressure of one conserved state.
struct PointState {
  double rho_inv, vx, vy, vz, p;
};

inline PointState point_state(double rho, double mx, double my, double mz, double rho_e, double gamma) {
  const double ir = 1.0 / rho;
  return {ir, mx * ir, my * ir, mz * ir, pressure(ir, mx, my, mz, rho_e, gamma)};
}

/// Contravariant velocity U = xi_t + grad(xi) . u (divided by J).
inline double contravariant_velocity(double mx, double my, double mz, double mt, double vx, double vy, double vz) {
  return mt + mx * vx + my * vy + mz * vz;
}

/// Speed of sound a = sqrt(gamma p / rho) (|p|: a transient negative pressure is reported by the
/// positivity check, not turned into a NaN here).
inline double sound_speed(double p, double rho_inv, double gamma) { return std::sqrt(gamma * std::abs(p) * rho_inv); }

/// |grad xi| / J.
inline double metric_magnitude(double mx, double my, double mz) { return std::sqrt(mx * mx + my * my + mz * mz); }

/// Spectral radius of the flux Jacobian of one direction: sigma = |U| + a |grad xi| / J.
inline double spectral_radius(double uc, double a, double mag) { return std::abs(uc) + a * mag; }

/// sigma of one direction from the conserved state and that direction's metrics.
inline double spectral_radius(const double* u, double mx, double my, double mz, double mt, double gamma) {
  const PointState s = point_state(u[kRho], u[kMomX], u[kMomY], u[kMomZ], u[kEnergy], gamma);
  return spectral_radius(contravariant_velocity(mx, my, mz, mt, s.vx, s.vy, s.vz), sound_speed(s.p, s.rho_inv, gamma),
                         metric_magnitude(mx, my, mz));
}

/// Paper Eq. 1: the contravariant flux of one direction,
///   F_hat = [rho U, rho u U + xi_x p, rho v U + xi_y p, rho w U + xi_z p, (rho E + p) U - xi_t p] / J.
struct Flux {
  double c[kNumCons];
};
inline Flux euler_flux(double rho, double mx_, double my_, double mz_, double rho_e, double p, double uc, double mx,
                       double my, double mz, double mt) {
  return {{rho * uc, mx_ * uc + mx * p, my_ * uc + my * p, mz_ * uc + mz * p, (rho_e + p) * uc - mt * p}};
}

/// max(a, b) as std::max, but by value: a select that the vectoriser if-converts (std::max
/// returns a reference, which keeps a branch in the lane loops).
inline double max_of(double a, double b) { return a < b ? b : a; }

/// JST pressure sensor nu = |p+ - 2p + p-| / (p+ + 2p + p-).
inline double jst_sensor(double pm, double p0, double pp) {
  return std::abs(pp - 2.0 * p0 + pm) / std::abs(pp + 2.0 * p0 + pm);
}

/// JST coefficients of the face between nodes q and q+1, times the face spectral radius:
///   s = (sigma_q + sigma_{q+1}) / 2,  s eps2 = s k2 max(nu_q, nu_{q+1}),  s eps4 = s max(0, k4 - eps2).
/// The explicit dissipation and its implicit linearisation (frozen coefficients) use the same.
struct JstFace {
  double e2, e4;
};
inline JstFace jst_face(double sig0, double sig1, double nu0, double nu1, double k2, double k4) {
  const double s = 0.5 * (sig0 + sig1);
  const double eps2 = k2 * max_of(nu0, nu1);
  return {s * eps2, s * max_of(0.0, k4 - eps2)};
}

/// JST dissipative flux of one component at face q+1/2:
///   d = s [eps2 (u_{q+1} - u_q) - eps4 (u_{q+2} - 3 u_{q+1} + 3 u_q - u_{q-1})].
inline double jst_flux(const JstFace& f, double um1, double u0, double u1, double u2) {
  return f.e2 * (u1 - u0) - f.e4 * (u2 - 3.0 * u1 + 3.0 * u0 - um1);
}

/// Time terms of paper Eq. 3 at a node, one component:
///   J^-1 [(1+phi) U^p - (1+2 phi) U^n + phi U^{n-1}] / dt - U^p GCL
/// with ct = ((1+phi)/dt, -(1+2 phi)/dt, phi/dt) (all 0 for a steady iteration).
struct TimeCoefficients {
  double p = 0.0, n = 0.0, nm1 = 0.0;
};
inline TimeCoefficients time_coefficients(double dt, double phi) {
  if (!(dt > 0.0)) return {};
  return {(1.0 + phi) / dt, -(1.0 + 2.0 * phi) / dt, phi / dt};
}
inline double time_term(const TimeCoefficients& ct, double jinv, double gcl, double up, double un, double unm1) {
  return jinv * (ct.p * up + ct.n * un + ct.nm1 * unm1) - up * gcl;
}

// --- Diagonal implicit operator (Pulliam & Chaussee 1981) -----------------------------------------
// A_hat = T Lambda T^-1. The eigenvalue lambda0 = U is fourfold, so T^-1 and T are written with the
// spectral projectors instead of a tangent basis: dU = P0 dU + c+ r+ + c- r-, with the acoustic
// eigenvectors r+- = [1, u +- a n, H +- a u_n] and amplitudes c+- = (dp +- rho a n.du) / (2 a^2),
// n = grad xi / |grad xi|, (dp, du) the linearised primitive changes of dU.

/// What the transforms need at a node: eigenvalues lambda0 and a |grad xi|/J, and r+-.
struct Eigensystem {
  double l0, amag;            ///< lambda0 = U; lambda+- = l0 +- amag
  double mag;                 ///< |grad xi| / J
  double rho, p, a;           ///< density, pressure, speed of sound
  double vx, vy, vz, q2;      ///< velocity, |u|^2
  double nx, ny, nz;          ///< unit normal grad xi / |grad xi|
  double H;                   ///< total enthalpy (rho E + p) / rho
  double anx, any, anz, aun;  ///< a n, a u.n: r+- = [1, u +- a n, H +- a u.n]
};

inline Eigensystem eigensystem(double rho, double mx_, double my_, double mz_, double rho_e, double mx, double my,
                               double mz, double mt, double gamma) {
  const PointState s = point_state(rho, mx_, my_, mz_, rho_e, gamma);
  const double a = sound_speed(s.p, s.rho_inv, gamma);
  const double mag = metric_magnitude(mx, my, mz), im = 1.0 / mag;
  const double nx = mx * im, ny = my * im, nz = mz * im;
  const double un = nx * s.vx + ny * s.vy + nz * s.vz;
  Eigensystem e{};
  e.l0 = contravariant_velocity(mx, my, mz, mt, s.vx, s.vy, s.vz);
  e.amag = a * mag;
  e.mag = mag;
  e.rho = rho;
  e.p = s.p;
  e.a = a;
  e.vx = s.vx;
  e.vy = s.vy;
  e.vz = s.vz;
  e.q2 = s.vx * s.vx + s.vy * s.vy + s.vz * s.vz;
  e.nx = nx;
  e.ny = ny;
  e.nz = nz;
  e.H = (rho_e + s.p) * s.rho_inv;
  e.anx = a * nx;
  e.any = a * ny;
  e.anz = a * nz;
  e.aun = a * un;
  return e;
}

/// T^-1: the characteristic amplitudes of a conservative change r: w[0..4] = P0 r, w[5] = c+, w[6] = c-.
struct Characteristic {
  double w[7];
};
inline Characteristic to_characteristic(const Eigensystem& e, double gm1, double r0, double r1, double r2, double r3,
                                        double r4) {
  const double ir = 1.0 / e.rho;
  const double dux = (r1 - e.vx * r0) * ir, duy = (r2 - e.vy * r0) * ir, duz = (r3 - e.vz * r0) * ir;
  const double dp = gm1 * (r4 - (e.vx * r1 + e.vy * r2 + e.vz * r3) + 0.5 * e.q2 * r0);
  const double dun = e.nx * dux + e.ny * duy + e.nz * duz;
  const double i2a2 = 0.5 / (e.a * e.a);
  const double c_plus = (dp + e.rho * e.a * dun) * i2a2, c_minus = (dp - e.rho * e.a * dun) * i2a2;
  return {{r0 - c_plus - c_minus, r1 - c_plus * (e.vx + e.anx) - c_minus * (e.vx - e.anx),
           r2 - c_plus * (e.vy + e.any) - c_minus * (e.vy - e.any), r3 - c_plus * (e.vz + e.anz) - c_minus * (e.vz - e.anz),
           r4 - c_plus * (e.H + e.aun) - c_minus * (e.H - e.aun), c_plus, c_minus}};
}

/// T: dU = P0 dU + c+ r+ + c- r- from the amplitudes w (r+- from the stored velocity, a n, H, a u.n).
struct Conservative {
  double c[kNumCons];
};
inline Conservative from_characteristic(const double w[7], double vx, double vy, double vz, double H, double anx,
                                        double any, double anz, double aun) {
  return {{w[0] + w[5] + w[6], w[1] + w[5] * (vx + anx) + w[6] * (vx - anx), w[2] + w[5] * (vy + any) + w[6] * (vy - any),
           w[3] + w[5] * (vz + anz) + w[6] * (vz - anz), w[4] + w[5] * (H + aun) + w[6] * (H - aun)}};
}

}  // namespace aero::fluid::kernels
