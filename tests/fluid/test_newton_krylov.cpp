// Newton-Krylov subiterations (newton_krylov.hpp, SubiterationMethod::gmres): the same discrete
// solution of Eq. 3 as the factored subiterations, a preserved uniform stream on a deforming
// grid, and the convergence per unit work against the factored scheme at the coupled time step
// on the coarse delta wing (docs/fluid.md, "Newton-Krylov subiterations").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <vector>

#include "fluid_node/core/deforming_flow.hpp"
#include "tests/fluid/bending_motion.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;
constexpr double kPi = std::numbers::pi;

using testing::bending;
using testing::wing_plane;

void use_gmres(EulerSolver& s, int m, double forcing, int cycles) {
  SchemeParameters& p = s.mutable_parameters();
  p.subiteration_method = SubiterationMethod::gmres;
  p.krylov_dimension = m;
  p.krylov_forcing = forcing;
  p.krylov_cycles = cycles;
}

// ------------------------------------------------------------------------------------------------
// The coupled step on the coarse wing (the setup of SubiterationConvergence.*): M 0.87, alpha 0,
// 41x31x45, bending 4 mm at 19.1 Hz, dt = 0.30 c_r/U (131 steps a period), dtau = dt, CFL_tau 20,
// 20 warm steps of 10 factored subiterations, no first-iterate extrapolation; then step 21 with
// either method from the same warm state.

struct CoarseWingStep {
  DeltaWingGridSpec spec;
  StructuredGrid grid;
  WingPlane plane;
  double dt = 0.30, omega = 0.0;
};

CoarseWingStep coarse_wing() {
  CoarseWingStep c;
  c.spec.n = {41, 31, 45};
  c.spec.surface.n_chord = 21;
  c.spec.surface.n_span = 17;
  c.spec.wall_spacing = 2e-3;
  c.grid = make_delta_wing_grid(c.spec);
  c.plane = wing_plane(c.spec);
  c.omega = 2.0 * kPi / (131.0 * c.dt);
  return c;
}

DeformingGridFlow warm_flow(const CoarseWingStep& c, int warm_steps) {
  SchemeParameters par;
  par.pseudo_cfl = 20.0;
  EulerSolver solver(c.grid, par, FreeStream{0.87, 0.0});
  solver.apply_boundary_conditions();
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(c.grid, c.plane, kRootChordM), c.dt);
  for (int n = 1; n <= warm_steps; ++n) {
    flow.begin_step();
    flow.move_grid(bending(c.grid, c.plane, 0.004 * std::sin(c.omega * n * c.dt)));
    for (int p = 0; p < 10; ++p) flow.subiteration(c.dt);
    flow.commit();
  }
  flow.begin_step();
  flow.move_grid(bending(c.grid, c.plane, 0.004 * std::sin(c.omega * (warm_steps + 1) * c.dt)));
  return flow;
}

struct Trace {
  std::vector<double> residual;    ///< RMS J R_rho of the iterate before each subiteration
  std::vector<double> update_rms;  ///< RMS of each subiteration's update
  std::vector<int> evaluations;    ///< residual evaluations after each subiteration (cumulative)
  std::vector<double> error;       ///< RMS of U - U* after each subiteration (U*: converged step)
  double seconds = 0.0;            ///< CPU time of all subiterations (1 thread: the compute time, load-independent)
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

Trace measure(DeformingGridFlow flow, int subits, const std::vector<double>* converged = nullptr) {
  Trace t;
  int evals = 0;
  double seconds = 0.0;
  for (int p = 0; p < subits; ++p) {
    const double t0 = cpu_seconds();
    t.residual.push_back(flow.subiteration(flow.dt()));
    seconds += cpu_seconds() - t0;
    if (converged) t.error.push_back(rms_difference(flow.solver().state(), *converged));
    t.update_rms.push_back(flow.solver().last_update_norm().rms);
    evals += flow.solver().parameters().subiteration_method == SubiterationMethod::gmres
                 ? flow.solver().krylov_statistics().residual_evaluations
                 : 1;
    t.evaluations.push_back(evals);
  }
  t.seconds = seconds;
  return t;
}

/// RMS of J R_rho (the solver's residual measure) of the flow's current iterate: one extra
/// residual evaluation on a copy, outside the counted work.
double residual_now(const DeformingGridFlow& flow) {
  EulerSolver s = flow.solver();
  s.compute_residual(flow.dt(), s.step_phi());
  return s.scale_residual(0.0, flow.dt(), s.step_phi());
}

TEST(NewtonKrylov, ConvergesFasterPerResidualEvaluationAtTheCoupledStepOnTheCoarseWing) {
  // Step 21 of the coupled setup, from the same warm state with both methods, 60 residual
  // evaluations each (factored runs on to 80 for the comparison per CPU second): factored, 60 subiterations (1 residual evaluation + 1 factored-operator
  // application each); gmres with m = 5 Krylov vectors, 10 subiterations (6 + 5 each). The error
  // is the RMS distance to the step converged to round-off (gmres, 10 vectors x 4 cycles,
  // 10 subiterations: R 1e-3 -> 8e-15).
  // Measured (Release, 1 thread):
  //   error after 60 evaluations: factored 3.56e-08, gmres 8.47e-09 (4.2x smaller);
  //   residual RMS J R_rho after 54 evaluations (the last both have; 1.08e-03 at the start):
  //              factored 6.26e-06, gmres 1.37e-06 (4.6x smaller);
  //   update RMS drop over the 60 evaluations: factored 3.07 orders (1.39e-05 -> 1.19e-08),
  //              gmres 3.12 orders (3.18e-05 -> 2.42e-08): the same (a Newton update is about
  //              the iterate's error, a factored one a fraction of it, so the update norms of the
  //              two methods are not comparable; the error and the residual are).
  //   CPU time per subiteration (printed, not asserted): factored 0.0121 s, gmres 0.0889 s
  //              (7.3 factored subiterations; 0.0148 s per residual evaluation against 0.0121).
  // Asserted with a margin of about 1.5 on the ratios: error 2.8x and residual 3x smaller with
  // gmres at equal residual evaluations, update drop >= 2.5 orders, error falling every
  // subiteration.
  const CoarseWingStep c = coarse_wing();
  const DeformingGridFlow warm = warm_flow(c, 20);
  DeformingGridFlow ref = warm;
  use_gmres(ref.solver(), 10, 1e-10, 4);
  for (int p = 0; p < 10; ++p) ref.subiteration(ref.dt());
  const double ref_residual = residual_now(ref);
  std::printf("converged step: RMS J R_rho %.2e\n", ref_residual);
  ASSERT_LT(ref_residual, 1e-12) << "the reference step did not converge";
  const std::vector<double> converged = ref.solver().state();

  const Trace f = measure(warm, 80, &converged);  // 80: the error at the CPU time of 10 gmres subiterations
  DeformingGridFlow g = warm;
  use_gmres(g.solver(), 5, 1e-3, 1);
  const Trace k = measure(g, 10, &converged);
  ASSERT_EQ(k.evaluations.back(), 60) << "a gmres subiteration with 5 vectors costs 6 residual evaluations";
  for (const Trace* t : {&f, &k}) {
    const bool gm = t == &k;
    std::printf("%s: %.4f s CPU per subiteration, %.4f s per residual evaluation\n", gm ? "gmres(5)" : "factored",
                t->seconds / static_cast<double>(t->residual.size()), t->seconds / t->evaluations.back());
    for (std::size_t p = 0; p < t->residual.size(); ++p)
      std::printf("  %-8s subit %2zu evals %2d  residual before %.3e  update %.3e  error after %.3e\n", gm ? "gmres" : "factored",
                  p + 1, t->evaluations[p], t->residual[p], t->update_rms[p], t->error[p]);
  }
  const double err_f = f.error[59], err_k = k.error.back();    // after 60 evaluations
  const double res_f = f.residual[54], res_k = k.residual[9];  // after 54 evaluations
  const double drop_f = std::log10(f.update_rms.front() / f.update_rms[59]);
  const double drop_k = std::log10(k.update_rms.front() / k.update_rms.back());
  std::printf("after 60 evaluations: error factored %.3e gmres %.3e (x%.2f); residual after 54: %.3e %.3e (x%.2f); "
              "update drop %.2f %.2f orders\n",
              err_f, err_k, err_f / err_k, res_f, res_k, res_f / res_k, drop_f, drop_k);
  // Per CPU second (printed only: the ratio moves with the machine's load).
  const double per_f = f.seconds / static_cast<double>(f.residual.size());
  const std::size_t nf = std::min<std::size_t>(f.error.size(), static_cast<std::size_t>(std::lround(k.seconds / per_f)));
  std::printf("at gmres's CPU time %.3f s (%zu factored subiterations): error factored %.3e gmres %.3e (x%.2f)\n", k.seconds,
              nf, f.error[nf - 1], err_k, f.error[nf - 1] / err_k);
  EXPECT_GT(err_f / err_k, 2.8) << "gmres no longer converges clearly faster per residual evaluation";
  EXPECT_GT(res_f / res_k, 3.0);
  EXPECT_GT(drop_k, 2.5);
  for (std::size_t p = 1; p < k.error.size(); ++p) EXPECT_LT(k.error[p], k.error[p - 1]) << "gmres subiteration " << p + 1;
}

// ------------------------------------------------------------------------------------------------
// A small wing (27 x 19 x 21, mild clustering, M 0.6, alpha 2 deg from the uniform stream).

DeltaWingGridSpec small_wing_spec() {
  DeltaWingGridSpec sp;
  sp.n = {27, 19, 21};
  sp.surface.n_chord = 11;
  sp.surface.n_span = 9;
  sp.wall_spacing = 0.03;
  sp.upstream = sp.downstream = sp.normal = 1.5;
  return sp;
}

EulerSolver small_wing_solver(const StructuredGrid& g, const SchemeParameters& par) {
  EulerSolver s(g, par, FreeStream{0.6, 2.0 * kPi / 180.0});
  s.apply_boundary_conditions();
  s.set_time_levels_from_state();
  return s;
}

TEST(NewtonKrylov, ConvergesToTheFactoredSchemesSolutionOnADeformingGrid) {
  // The small wing bending, one step converged to round-off by each method from the same state.
  // Both methods iterate to R(U) = 0 of Eq. 3 on the interior with the same boundary conditions,
  // so the converged iterates are the same discrete solution: required equal to 1e-9 (the
  // residual is below 1e-12 in both; the step changes U by ~1e-3, so a wrong solution would show).
  const DeltaWingGridSpec sp = small_wing_spec();
  const auto g = make_delta_wing_grid(sp);
  const WingPlane w = wing_plane(sp);
  EulerSolver solver = small_wing_solver(g, SchemeParameters{});
  const double dt = 0.1;
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, w, kRootChordM), dt);
  testing::begin_fourth_bending_step(flow, g, w, dt);
  DeformingGridFlow fac = flow, kry = flow;
  double r_f = 1.0;
  int p_f = 0;
  for (; p_f < 400 && r_f > 1e-13; ++p_f) r_f = fac.subiteration(0.25 * dt);
  use_gmres(kry.solver(), 10, 1e-10, 3);
  double r_k = 1.0;
  int p_k = 0;
  for (; p_k < 30 && r_k > 1e-13; ++p_k) r_k = kry.subiteration(0.25 * dt);
  r_f = residual_now(fac);
  r_k = residual_now(kry);
  double diff = 0.0, change = 0.0;
  for (std::size_t q = 0; q < fac.solver().state().size(); ++q) {
    diff = std::max(diff, std::abs(fac.solver().state()[q] - kry.solver().state()[q]));
    change = std::max(change, std::abs(fac.solver().state()[q] - fac.solver().level_n()[q]));
  }
  std::printf("factored %d subiterations (residual %.2e), gmres %d (residual %.2e): largest |U_f - U_g| %.2e, "
              "largest change of the step %.2e\n",
              p_f, r_f, p_k, r_k, diff, change);
  EXPECT_LT(r_f, 1e-12);
  EXPECT_LT(r_k, 1e-12);
  EXPECT_GT(change, 1e-4) << "the step changes nothing: the comparison would be empty";
  EXPECT_LT(diff, 1e-9) << "gmres and factored subiterations converge to different solutions";
}

TEST(NewtonKrylov, RepeatsBitwiseFromTheCommittedState) {
  // The coupler repeats a step from the committed state and expects identical displacements to
  // give identical results (DeformingGridFlow's step protocol): the gmres subiterations keep no
  // state between calls but their workspace, and their reductions sum in a fixed order.
  const DeltaWingGridSpec sp = small_wing_spec();
  const auto g = make_delta_wing_grid(sp);
  const WingPlane w = wing_plane(sp);
  SchemeParameters par;
  par.subiteration_method = SubiterationMethod::gmres;
  EulerSolver solver = small_wing_solver(g, par);
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, w, kRootChordM), 0.1);
  std::vector<double> first;
  for (int rep = 0; rep < 2; ++rep) {
    flow.begin_step();
    for (int p = 0; p < 3; ++p) {
      flow.move_grid(bending(g, w, 0.01 + 1e-4 * p));
      flow.subiteration(0.1);
    }
    if (rep == 0) {
      first = flow.solver().state();
      EXPECT_NE(first, flow.solver().level_n()) << "the subiterations changed nothing";
    } else {
      EXPECT_EQ(flow.solver().state(), first) << "the repeated step differs";
    }
  }
}

TEST(NewtonKrylov, StatisticsCountTheWorkAndTheBufferIsReused) {
  // One gmres subiteration with m vectors and one cycle: m + 1 residual evaluations and m
  // factored-operator applications (the first is the factored update itself); no allocation
  // after the first call (the solver's bytes stay the same).
  EulerSolver s = small_wing_solver(make_delta_wing_grid(small_wing_spec()), SchemeParameters{});
  use_gmres(s, 4, 1e-12, 1);
  s.begin_step();
  s.subiteration(0.1, 0.1);
  const std::size_t bytes = s.bytes_allocated();
  const KrylovStatistics st = s.krylov_statistics();
  EXPECT_EQ(st.krylov_vectors, 4);
  EXPECT_EQ(st.residual_evaluations, 5);
  EXPECT_EQ(st.preconditioner_applications, 4);
  EXPECT_EQ(st.cycles, 1);
  EXPECT_GT(st.scaled_residual_norm, 0.0);
  EXPECT_LT(st.linear_relative_residual, 1.0);
  s.mutable_parameters().krylov_cycles = 3;
  s.subiteration(0.1, 0.1);
  EXPECT_EQ(s.krylov_statistics().cycles, 3) << "restarts do not run";
  EXPECT_EQ(s.krylov_statistics().krylov_vectors, 12);
  EXPECT_EQ(s.krylov_statistics().residual_evaluations, 13);
  EXPECT_EQ(s.krylov_statistics().preconditioner_applications, 12) << "m per cycle (a restart's first vector included)";
  EXPECT_EQ(s.bytes_allocated(), bytes) << "the gmres workspace is allocated again";
}

}  // namespace
}  // namespace aero::fluid
