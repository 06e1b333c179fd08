#pragma once
// Von Neumann analysis of the Newton-like subiterations of paper Eq. 3 (Attar & Gordnier 2005,
// section 2.2): the three-factor implicit operator with central differences and JST
// fourth-difference dissipation (explicit on the right-hand side, `implicit_dissipation` times it
// on the left), linearised about a uniform stream on a uniform Cartesian grid.
//
// On such a grid the eigenvector matrices T_d are constant, so the diagonal form of Pulliam &
// Chaussee (1981) equals the full-Jacobian factored operator: the analysis covers the
// approximate-factorisation error, which is what limits the subiterations at large directional
// Courant numbers. The subiteration error e^p = U^p - U^{n+1} obeys (primitive variables, any
// constant change of variables is a similarity and keeps the spectral radius)
//   e^{p+1} = G e^p,  G = I - M^{-1} h [ (1 + phi) / dt I + L ],
//   L   = sum_d [ i A_d sin(theta_d) / D_d + (s_d / D_d) 16 k4 sin^4(theta_d / 2) I ],
//   M   = prod_{d = xi, eta, zeta} [ I + h ( i A_d sin(theta_d) / D_d + c (s_d / D_d) 16 k4 sin^4(theta_d / 2) I ) ],
// with s_d = |u_d| + a the spectral radius, D_d the grid spacing, c = implicit_dissipation and h
// the subiteration step of EulerSolver (pseudo_time_step in euler_solver.hpp): phi_i dtau in the
// paper's scheme, bounded by the local pseudo-time Courant number CFL_tau when that is set. The
// directional Courant numbers nu_d = dt s_d / D_d are the inputs. rho(G) < 1 at every wave number
// is the condition for the subiterations to converge; at theta = 0, G = 1 - h (1 + phi) / dt (the
// rate of the smoothest error).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "fluid_node/core/euler_solver.hpp"

namespace aero::fluid::vonneumann {

struct Case {
  double mach = 0.87;                      ///< uniform stream along xi [-]
  std::array<double, 3> courant{1, 1, 1};  ///< nu_d = dt (|u_d| + a) / D_d [-]
  double phi = 0.5;                        ///< Eq. 3 [-]
  double dt_ratio = 1.0;                   ///< r = dtau / dt [-]
  double pseudo_cfl = 0.0;                 ///< CFL_tau of the pseudo-time bound, 0 = none [-]
  double k4 = 1.0 / 32.0;                  ///< JST fourth-difference coefficient [-]
  double implicit_dissipation = 2.0;       ///< c [-]
  int samples = 24;                        ///< wave numbers per direction over (-pi, pi]
};

struct Result {
  double spectral_radius = 0.0;          ///< max over the sampled wave numbers of rho(G) [-]
  std::array<double, 3> theta{0, 0, 0};  ///< where it is reached [rad]
  double smooth_rate = 0.0;              ///< rho(G) at theta = 0: 1 - h (1 + phi) / dt [-]
};

using Mat = Eigen::Matrix<std::complex<double>, 5, 5>;

/// Jacobian of the primitive-variable Euler fluxes (rho, u, v, w, p) in direction d about
/// rho = 1, a = 1, u = (mach, 0, 0).
inline Eigen::Matrix<double, 5, 5> primitive_jacobian(int d, double mach) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  const double ud = d == 0 ? mach : 0.0;
  for (int c = 0; c < 5; ++c) A(c, c) = ud;
  A(0, 1 + d) = 1.0;  // rho_t + rho du_d/dx_d
  A(1 + d, 4) = 1.0;  // u_d,t + p_d / rho
  A(4, 1 + d) = 1.0;  // p_t + rho a^2 du_d/dx_d
  return A;
}

/// The largest amplification of the subiteration error over the sampled wave numbers.
inline Result analyse(const Case& c) {
  constexpr double pi = 3.14159265358979323846;
  const std::complex<double> I(0.0, 1.0);
  const double dt = 1.0;
  std::array<Eigen::Matrix<double, 5, 5>, 3> A;
  std::array<double, 3> s{}, inv_dx{};
  double sum_sigma = 0.0;  // sum_d s_d / D_d
  for (int d = 0; d < 3; ++d) {
    A[static_cast<std::size_t>(d)] = primitive_jacobian(d, c.mach);
    s[static_cast<std::size_t>(d)] = (d == 0 ? c.mach : 0.0) + 1.0;
    // nu_d = dt s_d / D_d; a zero Courant number is a direction without differences (2D).
    inv_dx[static_cast<std::size_t>(d)] = c.courant[static_cast<std::size_t>(d)] / (dt * s[static_cast<std::size_t>(d)]);
    sum_sigma += s[static_cast<std::size_t>(d)] * inv_dx[static_cast<std::size_t>(d)];
  }
  // h J with J = 1 (unit volume per node in these units): the solver's own formula.
  const double phii = 1.0 / (1.0 + c.phi);
  const double h = pseudo_time_step(phii * c.dt_ratio * dt, sum_sigma, c.pseudo_cfl);
  Result res;
  res.smooth_rate = std::abs(1.0 - h * (1.0 + c.phi) / dt);
  const Mat Id = Mat::Identity();
  const int n = c.samples;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int e = 0; e < n; ++e) {
        const std::array<double, 3> th{-pi + 2.0 * pi * (a + 1) / n, -pi + 2.0 * pi * (b + 1) / n, -pi + 2.0 * pi * (e + 1) / n};
        Mat L = Mat::Zero(), M = Id;
        for (int d = 0; d < 3; ++d) {
          const std::size_t du = static_cast<std::size_t>(d);
          if (c.courant[du] == 0.0) continue;
          const double sn = std::sin(0.5 * th[du]);
          const double diss = s[du] * inv_dx[du] * 16.0 * c.k4 * sn * sn * sn * sn;
          const Mat conv = I * std::sin(th[du]) * inv_dx[du] * A[du].cast<std::complex<double>>();
          L += conv + diss * Id;
          M = M * (Id + h * (conv + c.implicit_dissipation * diss * Id));
        }
        const Mat G = Id - M.partialPivLu().solve(h * ((1.0 + c.phi) / dt * Id + L));
        const double r = G.eigenvalues().cwiseAbs().maxCoeff();
        if (r > res.spectral_radius) {
          res.spectral_radius = r;
          res.theta = th;
        }
      }
  return res;
}

}  // namespace aero::fluid::vonneumann
