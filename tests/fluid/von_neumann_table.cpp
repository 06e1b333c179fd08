// fluid_von_neumann: spectral radius of the subiteration error of paper Eq. 3 (von_neumann.hpp)
// for given directional Courant numbers, dtau/dt and pseudo-time Courant number. docs/fluid.md
// ("Subiterations at the coupled time step") quotes its tables.
//
//   fluid_von_neumann                         the tables of docs/fluid.md
//   fluid_von_neumann NU_XI NU_ETA NU_ZETA R CFL_TAU [MACH]
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

#include "tests/fluid/von_neumann.hpp"

using aero::fluid::vonneumann::analyse;
using aero::fluid::vonneumann::Case;

namespace {
void row(const Case& c) {
  const auto r = analyse(c);
  std::printf("  nu = (%7.2f, %7.2f, %7.2f)  r = %5.3f  CFL_tau = %5.1f  ->  rho(G) = %.4f  (smooth error %.4f) at theta = (%+.2f, %+.2f, %+.2f)\n",
              c.courant[0], c.courant[1], c.courant[2], c.dt_ratio, c.pseudo_cfl, r.spectral_radius, r.smooth_rate,
              r.theta[0], r.theta[1], r.theta[2]);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc >= 6) {
    Case c;
    c.courant = {std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3])};
    c.dt_ratio = std::atof(argv[4]);
    c.pseudo_cfl = std::atof(argv[5]);
    if (argc > 6) c.mach = std::atof(argv[6]);
    row(c);
    return 0;
  }
  std::printf("M = 0.87, phi = 1/2, k4 = 1/32, implicit dissipation 2 (von_neumann.hpp)\n");
  std::printf("1. The paper's step (no bound), the coarse wing's largest Courant numbers, r = dtau/dt:\n");
  for (double r : {1.0, 0.5, 0.25}) {
    Case c;
    c.courant = {58, 9, 192};
    c.dt_ratio = r;
    row(c);
  }
  std::printf("2. The same in 2D (no eta differences), as the plunging plate:\n");
  for (double r : {1.0, 0.5, 0.25}) {
    Case c;
    c.courant = {58, 0, 192};
    c.dt_ratio = r;
    row(c);
  }
  std::printf("3. No bound, two Courant numbers equal to nu, the third 100, r = 1:\n");
  for (double nu : {0.3, 0.5, 1.0, 2.0, 5.0}) {
    Case c;
    c.courant = {nu, nu, 100};
    row(c);
  }
  std::printf("4. Pseudo-time bound, r = 1, the coarse wing's largest Courant numbers:\n");
  for (double cfl : {2.0, 5.0, 10.0, 20.0, 50.0}) {
    Case c;
    c.courant = {58, 9, 192};
    c.pseudo_cfl = cfl;
    row(c);
  }
  std::printf("5. Pseudo-time bound CFL_tau = 10, r = 1, over Courant numbers:\n");
  for (double nu : {0.1, 1.0, 10.0, 100.0, 1000.0}) {
    {
      Case c;
      c.courant = {nu, nu, nu};
      c.pseudo_cfl = 10;
      row(c);
    }
    {
      Case c;
      c.courant = {nu, 0.1 * nu, 10 * nu};
      c.pseudo_cfl = 10;
      row(c);
    }
  }
  return 0;
}
