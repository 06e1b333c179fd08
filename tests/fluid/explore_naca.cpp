// Development driver: NACA 0012 O-grid steady run; prints residual, C_L, C_D, and the upper
// shock position (largest Cp rise along the upper surface).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tests/fluid/airfoil_case.hpp"

int main(int argc, char** argv) {
  const int ni = atoi(argv[1]), nk = atoi(argv[2]), iters = atoi(argv[3]);
  const double cfl = argc > 4 ? atof(argv[4]) : 5.0;
  const double ws = argc > 5 ? atof(argv[5]) : 0.0;
  auto r = aero::fluid::testing::run_naca0012(ni, nk, iters, cfl, true, ws);
  std::printf("final: CL %.4f CD %.5f CM %.4f shock x/c %.3f drop %.2f iters %d\n", r.cl, r.cd, r.cm, r.shock_upper, r.drop, r.iterations);
}
