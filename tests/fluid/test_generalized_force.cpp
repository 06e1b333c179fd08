// generalized_force (core/forces): the generalized aerodynamic force of a wing-surface shape.
// Exact identities with integrate_forces on a flow with a non-uniform wall pressure (a plunging
// plate after a few steps): phi = e_z gives the z force; the rigid-rotation field about the moment
// point, phi = (z - z_ref, 0, -(x - x_ref)) (displacement per unit nose-up pitch angle), gives the
// pitching moment M_y (both use the same quads, corner-averaged pressure and corner-averaged
// positions, so the identities hold to round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/grid_generation.hpp"
#include "tests/fluid/delta_case.hpp"
#include "tests/fluid/plate_case.hpp"

namespace aero::fluid {
namespace {

/// integrate_forces reads only the nodes of force_surface_boxes: with the state and the coordinates
/// of every other node NaN, the coefficients are bitwise the same (what lets a decomposed grid
/// gather only those boxes to rank 0 for the forces). On the delta wing (slot planes) and the
/// NACA 0012 O-grid (a slip-wall face patch, periodic around), with a non-uniform state.
TEST(IntegrateForces, ReadsOnlyTheForceSurfaceBoxes) {
  AirfoilOGridSpec os;
  os.n_around = 33;
  os.n_normal = 12;
  for (const StructuredGrid& g : {make_delta_wing_grid(testing::coarse_delta_spec()), make_naca0012_ogrid(os)}) {
    EulerSolver s(g, SchemeParameters{}, FreeStream{0.8, 0.03});
    const Primitive f = free_stream(0.8, 0.03, 1.4);
    for (std::size_t p = 0; p < g.points(); ++p) {
      const double* x = g.xyz.data() + 3 * p;
      const double w = std::sin(2.1 * x[0] - 1.1 * x[1] + 0.9 * x[2]);
      to_conserved(Primitive{f.rho * (1 + 0.05 * w), f.u, f.v, f.w, f.p * (1 + 0.07 * w)}, 1.4, s.state().data() + kNumCons * p);
    }
    const std::vector<IndexBox> boxes = force_surface_boxes(g);
    ASSERT_FALSE(boxes.empty());
    EulerSolver t = s;
    const double nan = std::nan("");
    std::size_t poisoned = 0;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          bool read = false;
          for (const IndexBox& b : boxes) read = read || b.contains(i, j, k);
          if (read) continue;
          const std::size_t p = g.index(i, j, k);
          for (int c = 0; c < kNumCons; ++c) t.state()[kNumCons * p + static_cast<std::size_t>(c)] = nan;
          for (int c = 0; c < 3; ++c) t.mutable_grid().xyz[3 * p + static_cast<std::size_t>(c)] = nan;
          ++poisoned;
        }
    EXPECT_GT(poisoned, g.points() / 2);
    ForceReference ref;
    const ForceCoefficients a = integrate_forces(s, ref), b = integrate_forces(t, ref);
    EXPECT_NE(a.cl, 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a.cf[static_cast<std::size_t>(c)], b.cf[static_cast<std::size_t>(c)]) << c;
    EXPECT_EQ(a.cm, b.cm);
  }
}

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
