// generalized_force (core/forces): the generalized aerodynamic force of a wing-surface shape.
// Exact identities with integrate_forces on a flow with a non-uniform wall pressure (a plunging
// plate after a few steps): phi = e_z gives the z force; the rigid-rotation field about the moment
// point, phi = (z - z_ref, 0, -(x - x_ref)) (displacement per unit nose-up pitch angle), gives the
// pitching moment M_y (both use the same quads, corner-averaged pressure and corner-averaged
// positions, so the identities hold to round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/fluid/plate_case.hpp"

namespace aero::fluid {
namespace {

TEST(GeneralizedForce, RigidShapesGiveTheForceAndMomentOfIntegrateForces) {
  PlateSlotGridSpec sp;
  sp.n_upstream = 8;
  sp.n_chord = 15;
  sp.n_downstream = 10;
  sp.n_normal = 16;
  sp.normal = sp.upstream = 5.0;
  sp.downstream = 8.0;
  const StructuredGrid g = make_plate_slot_grid(sp);
  EulerSolver solver(g, SchemeParameters{}, FreeStream{0.5, 0.02});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  const double dt = 0.2;
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, *g.slot, 1.0), dt);
  std::vector<double> d(3 * static_cast<std::size_t>(flow.motion().surface_points()), 0.0);
  for (int n = 0; n < 4; ++n) {
    for (std::size_t p = 2; p < d.size(); p += 3) d[p] = 0.03 * std::sin(0.8 * (n + 1) * dt);
    flow.begin_step();
    flow.move_grid(d);
    for (int s = 0; s < 3; ++s) flow.subiteration(0.5 * dt);
    flow.commit();
  }
  const auto& s = flow.solver();
  const auto& G = s.grid();
  const Slot& sl = *G.slot;
  ForceReference ref;
  ref.area = slot_planform_area(G);
  ref.moment_point = {0.25, 0.0, 0.0};
  const auto fc = integrate_forces(s, ref);
  const double qs = 0.5 * ref.area;  // q_inf S (non-dimensional)
  const int nc = sl.i1 - sl.i0 + 1, ns = sl.j1 - sl.j0 + 1;
  std::vector<double> ez(3 * static_cast<std::size_t>(nc * ns), 0.0), rot(ez.size(), 0.0);
  for (int j = 0; j < ns; ++j)
    for (int i = 0; i < nc; ++i) {
      const std::size_t q = 3 * static_cast<std::size_t>(i + nc * j);
      ez[q + 2] = 1.0;
      // Both faces share x and z to 5e-5 (the slot): use the lower face's node for the shape.
      const double* x = G.xyz.data() + 3 * G.index(sl.i0 + i, sl.j0 + j, sl.k_lower);
      rot[q] = x[2] - ref.moment_point[2];
      rot[q + 2] = -(x[0] - ref.moment_point[0]);
    }
  const double fz = fc.cf[2] * qs, my = fc.cm * qs * ref.length;
  ASSERT_GT(std::abs(fz), 1e-4);
  ASSERT_GT(std::abs(my), 1e-5);
  EXPECT_NEAR(generalized_force(s, ez), fz, 1e-12 * std::abs(fz));
  // The slot faces are 5e-5 apart, so the lower-face shape misses the upper face's z by that much:
  // |f_x| * 5e-5 at most.
  EXPECT_NEAR(generalized_force(s, rot), my, 1e-10 + 5e-5 * std::abs(fc.cf[0] * qs));
  EXPECT_THROW(static_cast<void>(generalized_force(s, std::vector<double>(5, 0.0))), std::invalid_argument);
}

}  // namespace
}  // namespace aero::fluid
