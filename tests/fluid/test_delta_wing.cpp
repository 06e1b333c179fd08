// Steady flow over the cropped delta wing (coarse grid): lift against the lift-curve slope of
// the Helmbold-Diederich / DATCOM formula for swept wings (USAF DATCOM 4.1.3.2), which holds to a
// few per cent for attached flow at small incidence. Wing (case file working values): root chord
// 15 in, semispan 9 in, LE sweep 47.8 deg, TE sweep -8.7 deg: aspect ratio A = (2b)^2 / S = 1.93,
// mid-chord sweep tan = 0.469.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/fluid/delta_case.hpp"

namespace aero::fluid {
namespace {

TEST(DeltaWingSteady, LiftMatchesDatcomSlopeAtMach05) {
  const auto spec = testing::coarse_delta_spec();
  const double b = spec.planform.semispan_m / spec.planform.root_chord_m;
  const double ct = spec.planform.tip_chord_m() / spec.planform.root_chord_m;
  const double S = 0.5 * (1.0 + ct) * b;  // semispan area [c_r^2]
  const double A = (2 * b) * (2 * b) / (2 * S);
  const double x_le_tip = spec.planform.x_le(spec.planform.semispan_m) / spec.planform.root_chord_m;
  const double tan_half = (x_le_tip + 0.5 * ct - 0.5) / b;
  const double cla = testing::datcom_lift_slope(A, tan_half, 0.5);
  const double cl_ref = cla * 2.0 * M_PI / 180.0;
  const auto r = testing::run_delta_steady(0.5, 2.0, 300, 20.0);
  std::printf("M 0.5 alpha 2: CL %.5f (DATCOM %.5f, A %.3f), residual drop %.2f in %d iterations\n", r.cl, cl_ref, A, r.drop,
              r.iterations);
  EXPECT_NEAR(A, 1.93, 0.01);
  EXPECT_NEAR(r.cl, cl_ref, 0.06 * cl_ref) << "lift at 2 deg, M = 0.5, against DATCOM (+-6%)";
  EXPECT_GT(r.drop, 3.0) << "the residual should fall at least 3 orders in 300 iterations";
}

}  // namespace
}  // namespace aero::fluid
