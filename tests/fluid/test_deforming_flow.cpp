// Deforming-grid flow (deforming_flow.hpp): geometric conservation (paper Eqs. 3 and 5), moving
// slip wall, repeatable subiterations from the committed state, exact checkpoint restart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "fluid_node/io/checkpoint.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;  // displacements are given in metres and divided by this
constexpr double kPi = std::numbers::pi;

DeltaWingGridSpec spec(bool wing) {
  DeltaWingGridSpec s;
  s.n = {41, 31, 45};
  s.surface.n_chord = 21;
  s.surface.n_span = 17;
  s.wall_spacing = 2e-3;
  s.with_wing = wing;
  return s;
}

WingPlane wing_plane(const DeltaWingGridSpec& s) {
  const auto [i_le, kl] = delta_wing_indices(s);
  return Slot{kl, i_le, i_le + s.surface.n_chord - 1, 0, s.surface.n_span - 1};
}

/// Harmonic displacement of the wing plane [m]: bending/twisting shape with all three components.
std::vector<double> harmonic(const StructuredGrid& g, const WingPlane& w, int nc, double amp, double phase) {
  std::vector<double> d;
  for (int j = w.j0; j <= w.j1; ++j)
    for (int i = w.i0; i <= w.i1; ++i) {
      const double* x = g.xyz.data() + 3 * g.index(i, j, w.k_lower);
      const double shape = 0.4 + x[1] * x[1] + 0.5 * x[0] * x[1];
      d.push_back(0.3 * amp * std::cos(phase) * x[1] * kRootChordM);
      d.push_back(0.2 * amp * std::sin(phase) * x[1] * kRootChordM);
      d.push_back(amp * std::sin(phase) * shape * kRootChordM);
    }
  (void)nc;
  return d;
}

std::vector<double> plunge(int points, double h) {
  std::vector<double> d(3 * static_cast<std::size_t>(points), 0.0);
  for (int p = 0; p < points; ++p) d[3 * static_cast<std::size_t>(p) + 2] = h * kRootChordM;
  return d;
}

/// Requirement (fluid part 2 issue): a uniform stream on a grid whose wing plane moves
/// harmonically by a few per cent of the chord stays uniform to 1e-12 over 100 steps. Eq. 3 with
/// the GCL term (Eq. 5) and time metrics differenced like the fluxes makes it exact, whatever the
/// deformation variant and the subiteration method; `subits` subiterations a step.
void uniform_stream_on_deforming_grid(const DeformationOptions& options, const SchemeParameters& par = {},
                                      int subits = 2) {
  const auto sp = spec(false);
  const auto g = make_delta_wing_grid(sp);
  const WingPlane w = wing_plane(sp);
  EulerSolver solver(g, par, FreeStream{0.87, 2.0 * kPi / 180.0});
  AlgebraicGridMotion mo(g, w, kRootChordM, options);
  const double dt = 0.05, omega = 2.0 * kPi / (40 * dt);  // 2.5 periods in 100 steps
  DeformingGridFlow flow(std::move(solver), std::move(mo), dt);
  const std::vector<double> u0 = flow.solver().state();
  double min_ratio = 1.0, max_speed = 0.0, max_disp = 0.0, gcl_defect = 0.0;
  for (int n = 0; n < 100; ++n) {
    flow.begin_step();
    const auto chk = flow.move_grid(harmonic(g, w, sp.surface.n_chord, 0.04, omega * (n + 1) * dt));
    min_ratio = std::min(min_ratio, chk.min_jinv_ratio);
    max_disp = std::max(max_disp, chk.max_surface_displacement);
    for (double v : flow.grid_velocity()) max_speed = std::max(max_speed, std::abs(v));
    if (n >= 1) {
      // The time metrics are the grid's real volume change: Eq. 5 with the backward difference
      // of Eq. 3 (phi = 1/2) holds to the truncation error, |defect| / |GCL| small.
      double num = 0.0, den = 0.0;
      const auto& m = flow.solver().metrics();
      for (std::size_t p = 0; p < g.points(); ++p) {
        const double jt = (1.5 * m.at(p)[kJinv] - 2.0 * flow.jinv_n()[p] + 0.5 * flow.jinv_nm1()[p]) / dt;
        num += std::abs(jt + m.at(p)[kGcl]);
        den += std::abs(m.at(p)[kGcl]);
      }
      ASSERT_GT(den, 0.0);
      gcl_defect = std::max(gcl_defect, num / den);
    }
    for (int p = 0; p < subits; ++p) flow.subiteration(dt);
    flow.commit();
  }
  double m = 0.0;
  for (std::size_t q = 0; q < u0.size(); ++q) m = std::max(m, std::abs(flow.solver().state()[q] - u0[q]));
  std::printf("deforming grid: largest wing displacement %.3f c_r, smallest volume ratio %.3f, largest grid speed %.3f "
              "U_inf, relative GCL defect %.2e, max change %.2e\n",
              max_disp, min_ratio, max_speed, gcl_defect, m);
  EXPECT_GT(max_disp, 0.04) << "the grid does not deform strongly";
  EXPECT_LT(min_ratio, 0.98);
  EXPECT_GT(max_speed, 0.05);
  EXPECT_LT(gcl_defect, 0.05) << "time metrics inconsistent with the volume change (Eq. 5)";
  EXPECT_LT(m, 1e-12) << "uniform stream not preserved on the deforming grid";
  if (par.subiteration_method == SubiterationMethod::gmres) {
    EXPECT_EQ(flow.solver().krylov_statistics().residual_evaluations, par.krylov_dimension + 1) << "gmres did not run";
  }
}

TEST(DeformingGrid, UniformStreamPreservedOnStronglyDeformingGrid) { uniform_stream_on_deforming_grid({}); }

TEST(DeformingGrid, UniformStreamPreservedOnStronglyDeformingGridDiffuse) {
  DeformationOptions o;
  o.kind = DeformationKind::kDiffuse;
  uniform_stream_on_deforming_grid(o);
}

TEST(DeformingGrid, UniformStreamPreservedOnStronglyDeformingGridWithGmresSubiterations) {
  // The same with Newton-Krylov subiterations (newton_krylov.hpp): the uniform stream is the
  // exact solution of Eq. 3 whatever the subiteration, and the finite-difference Jacobian
  // products, whose perturbation has the size of 1e-6, must not leave anything behind.
  SchemeParameters par;
  par.subiteration_method = SubiterationMethod::gmres;
  par.krylov_dimension = 2;                      // the property depends on neither; m = 2 and one subiteration a
  uniform_stream_on_deforming_grid({}, par, 1);  // step keep the test as cheap as the factored one
}

TEST(DeformingGrid, MovingSlipWallHasNoRelativeNormalVelocity) {
  const auto sp = spec(true);
  const auto g = make_delta_wing_grid(sp);
  EulerSolver solver(g, SchemeParameters{}, FreeStream{0.5, 0.0});
  AlgebraicGridMotion mo(g, *g.slot, kRootChordM);
  const int npts = mo.surface_points();
  const double dt = 0.05;
  DeformingGridFlow flow(std::move(solver), std::move(mo), dt);
  flow.begin_step();
  // Pitch-and-plunge so that the wall normal and its speed vary over the wing.
  std::vector<double> d = plunge(npts, 0.01);
  for (int p = 0; p < npts; ++p) {
    const double x = g.xyz[3 * g.index(g.slot->i0 + p % sp.surface.n_chord, p / sp.surface.n_chord, g.slot->k_lower)];
    d[3 * static_cast<std::size_t>(p) + 2] += 0.02 * (x - 0.5) * kRootChordM;
  }
  flow.move_grid(d);
  auto& s = flow.solver();
  s.apply_boundary_conditions();
  const Slot sl = *g.slot;
  double worst = 0.0, wall_speed = 0.0;
  for (int j = sl.j0; j <= sl.j1; ++j)
    for (int i = sl.i0; i <= sl.i1; ++i)
      for (int k : {sl.k_lower, sl.k_lower + 1}) {
        const std::size_t p = g.index(i, j, k);
        const NodeMetrics m = s.metrics().at(p);
        const double* u = s.state().data() + 5 * p;
        const double* xt = flow.grid_velocity().data() + 3 * p;
        const double nm = std::sqrt(m[kZetaX] * m[kZetaX] + m[kZetaY] * m[kZetaY] + m[kZetaZ] * m[kZetaZ]);
        double rel = 0.0, vw = 0.0;
        for (int c = 0; c < 3; ++c) {
          rel += (u[1 + c] / u[0] - xt[c]) * m[kZetaX + c] / nm;
          vw += xt[c] * m[kZetaX + c] / nm;
        }
        worst = std::max(worst, std::abs(rel));
        wall_speed = std::max(wall_speed, std::abs(vw));
      }
  EXPECT_GT(wall_speed, 0.1) << "the wall does not move";
  EXPECT_LT(worst, 1e-13) << "relative normal velocity at the moving wall";
}

/// Two steps of a pitching-plunging wing with different displacements in every subiteration.
void run_steps(DeformingGridFlow& f, int first_step, int steps, int npts) {
  for (int n = first_step; n < first_step + steps; ++n) {
    f.begin_step();
    for (int p = 0; p < 3; ++p) {
      f.move_grid(plunge(npts, 0.01 * std::sin(0.3 * (n + 1)) + 1e-4 * p));
      f.subiteration(0.05);
    }
    f.commit();
  }
}

TEST(DeformingGrid, SubiterationsRepeatBitwiseFromTheCommittedState) {
  const auto sp = spec(true);
  const auto g = make_delta_wing_grid(sp);
  EulerSolver solver(g, SchemeParameters{}, FreeStream{0.5, 2.0 * kPi / 180.0});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  AlgebraicGridMotion mo(g, *g.slot, kRootChordM);
  const int npts = mo.surface_points();
  DeformingGridFlow flow(std::move(solver), std::move(mo), 0.05);
  run_steps(flow, 0, 2, npts);
  std::vector<double> first_u, first_x;
  for (int rep = 0; rep < 3; ++rep) {
    flow.begin_step();
    for (int p = 0; p < 4; ++p) {
      flow.move_grid(plunge(npts, 0.012 + 1e-4 * p));
      flow.subiteration(0.05);
    }
    if (rep == 0) {
      first_u = flow.solver().state();
      first_x = flow.solver().grid().xyz;
      EXPECT_NE(first_u, flow.solver().level_n()) << "the subiterations changed nothing";
    } else {
      EXPECT_EQ(flow.solver().state(), first_u) << "repetition " << rep << " differs";
      EXPECT_EQ(flow.solver().grid().xyz, first_x);
    }
  }
}

TEST(DeformingGrid, FoldingMoveThrowsAndRestoresTheGrid) {
  const auto sp = spec(true);
  const auto g = make_delta_wing_grid(sp);
  DeformingGridFlow flow(EulerSolver(g, SchemeParameters{}, FreeStream{0.5, 0.0}), AlgebraicGridMotion(g, *g.slot, kRootChordM), 0.05);
  flow.begin_step();
  const auto ok = flow.move_grid(plunge(flow.motion().surface_points(), 0.01));
  EXPECT_GT(ok.min_jinv_ratio, 0.5);
  EXPECT_GT(ok.min_jinv, 0.0);
  std::vector<double> d(3 * static_cast<std::size_t>(flow.motion().surface_points()), 0.0);
  d[3 * static_cast<std::size_t>(5 + sp.surface.n_chord * 4) + 2] = -3.0 * kRootChordM;
  EXPECT_THROW(flow.move_grid(d), GridFoldError);
  EXPECT_EQ(flow.solver().grid().xyz, flow.coordinates_n()) << "the folded grid was left in place";
}

TEST(DeformingGrid, CheckpointRestartIsExact) {
  const auto sp = spec(true);
  const auto g = make_delta_wing_grid(sp);
  auto make = [&] {
    EulerSolver solver(g, SchemeParameters{}, FreeStream{0.5, 2.0 * kPi / 180.0});
    solver.apply_boundary_conditions();
    solver.set_time_levels_from_state();
    return DeformingGridFlow(std::move(solver), AlgebraicGridMotion(g, *g.slot, kRootChordM), 0.05);
  };
  auto a = make();
  const int npts = a.motion().surface_points();
  run_steps(a, 0, 2, npts);
  const auto path = (std::filesystem::temp_directory_path() / "fluid_checkpoint_test.bin").string();
  io::write_checkpoint(path, g.n, a.committed());
  run_steps(a, 2, 2, npts);

  auto b = make();
  b.restore(io::read_checkpoint(path, g.n));
  EXPECT_EQ(b.step(), 2);
  run_steps(b, 2, 2, npts);
  EXPECT_EQ(b.solver().level_n(), a.solver().level_n());
  EXPECT_EQ(b.solver().level_nm1(), a.solver().level_nm1());
  EXPECT_EQ(b.coordinates_n(), a.coordinates_n());
  EXPECT_EQ(b.time(), a.time());
  EXPECT_THROW(io::read_checkpoint(path, {g.n[0] + 1, g.n[1], g.n[2]}), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace aero::fluid
