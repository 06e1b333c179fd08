#pragma once
// Quasi-2D thin flat plate in harmonic plunge (make_plate_slot_grid: the wing's slot topology,
// full span, symmetry on both spanwise faces), on the deforming grid of DeformingGridFlow, with the
// lift coefficient history and its least-squares harmonic fit. Shared by the Theodorsen
// verification test and the exploration driver (explore_plate.cpp) that makes the docs tables.
//
// Non-dimensional: chord c = 1 (the solver's length unit; b = 1/2), time t U/c. Reduced frequency
// k = omega b / U = omega / 2. Motion h(t) = h0 sin(omega t) (z up), started impulsively from the
// uniform stream at alpha = 0 (an exact steady solution of the aligned plate); the first periods
// carry the start-up transient (Wagner-like wake build-up and an acoustic pulse) and are discarded.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "tests/fluid/theodorsen.hpp"

namespace aero::fluid::testing {

struct PlungeCase {
  double k = 0.2;  ///< reduced frequency omega b / U
  double mach = 0.3;
  double amplitude_b = 0.1;  ///< h0 / b
  double periods = 4.0;      ///< simulated periods
  int fit_periods = 1;       ///< last periods used for the fit
  int steps_per_period = 64;
  int subiterations = 3;     ///< per step (maximum when tolerance > 0)
  double tolerance = 0.0;    ///< > 0: stop the subiterations below this density residual
  double dtau_ratio = 0.25;  ///< dtau / dt
  double phi = 0.5;
  PlateSlotGridSpec grid;
  int trace_step = -1;       ///< >= 0: print every subiteration residual of this step (stdout)
  bool trace_nodes = false;  ///< with trace_step: print the nodes of the largest |J R_rho| after it
};

struct PlungeResult {
  HarmonicFit fit;                  ///< of C_L over the last fit_periods periods
  double cl_per_amplitude = 0.0;    ///< fitted |C_L| / (h0 / b)
  double phase_deg = 0.0;           ///< fitted phase of C_L relative to h(t) [deg], in (-180, 180]
  double max_last_residual = 0.0;   ///< largest residual after the last subiteration (fit window)
  double mean_subiterations = 0.0;  ///< per step (fit window)
  double mean_residual_drop = 0.0;  ///< log10(first / last subiteration residual) per step, mean over the fit window
  double seconds = 0.0;
  std::vector<double> t, cl;  ///< whole history
  int nodes = 0;
};

inline PlungeResult run_plunge(const PlungeCase& pc) {
  const auto t0 = std::chrono::steady_clock::now();
  const StructuredGrid g = make_plate_slot_grid(pc.grid);
  SchemeParameters par;
  par.phi = pc.phi;
  EulerSolver solver(g, par, FreeStream{pc.mach, 0.0});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  const double omega = 2.0 * pc.k;
  const double dt = 2.0 * std::numbers::pi / omega / pc.steps_per_period;
  // Length unit of the displacements = the chord (root_chord_m = 1: "metres" are chords here).
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, *g.slot, 1.0), dt);
  const int np = flow.motion().surface_points();
  std::vector<double> d(3 * static_cast<std::size_t>(np), 0.0);
  const double h0 = pc.amplitude_b * 0.5;
  ForceReference ref;
  ref.area = slot_planform_area(g);  // chord x span width
  const int steps = static_cast<int>(std::lround(pc.periods * pc.steps_per_period));
  const int fit_from = steps - pc.fit_periods * pc.steps_per_period;
  PlungeResult res;
  res.nodes = static_cast<int>(g.points());
  std::vector<double> tf, cf;
  double sub_count = 0.0, drop_sum = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = (n + 1) * dt;
    for (int p = 0; p < np; ++p) d[3 * static_cast<std::size_t>(p) + 2] = h0 * std::sin(omega * t);
    flow.begin_step();
    flow.move_grid(d);
    double r = 0.0, r_first = 0.0;
    int used = 0;
    for (int p = 0; p < pc.subiterations; ++p) {
      r = flow.subiteration(pc.dtau_ratio * dt);
      if (p == 0) r_first = r;
      if (n == pc.trace_step) std::printf("step %d subiteration %d residual %.4e\n", n, p + 1, r);
      ++used;
      if (pc.tolerance > 0.0 && p > 0 && r <= pc.tolerance) break;
    }
    if (n == pc.trace_step && pc.trace_nodes) {
      auto& sv = flow.solver();
      sv.compute_residual(dt, sv.step_phi());
      const auto& R = sv.residual();
      const auto& G = sv.grid();
      std::vector<std::pair<double, std::size_t>> big;
      for (std::size_t q = 0; q < G.points(); ++q)
        if (!sv.bc_mask()[q]) big.emplace_back(std::abs(R[kNumCons * q] / sv.metrics().at(q)[kJinv]), q);
      std::partial_sort(big.begin(), big.begin() + 8, big.end(), [](auto& a, auto& b) { return a.first > b.first; });
      for (int e = 0; e < 8; ++e) {
        const std::size_t q = big[static_cast<std::size_t>(e)].second;
        std::printf("  |J R_rho| %.3e at (%zu,%zu,%zu)\n", big[static_cast<std::size_t>(e)].first, q % static_cast<std::size_t>(G.n[0]),
                    (q / static_cast<std::size_t>(G.n[0])) % static_cast<std::size_t>(G.n[1]), q / static_cast<std::size_t>(G.n[0] * G.n[1]));
      }
    }
    flow.commit();
    const double cl = integrate_forces(flow.solver(), ref).cl;
    res.t.push_back(t);
    res.cl.push_back(cl);
    if (n >= fit_from) {
      tf.push_back(t);
      cf.push_back(cl);
      res.max_last_residual = std::max(res.max_last_residual, r);
      sub_count += used;
      if (r > 0.0 && r_first > 0.0) drop_sum += std::log10(r_first / r);
    }
  }
  if (tf.size() < 4) return res;  // no fit window (e.g. a short smoke run)
  res.mean_residual_drop = drop_sum / static_cast<double>(tf.size());
  res.fit = fit_harmonic(tf, cf, omega);
  res.cl_per_amplitude = res.fit.amplitude / pc.amplitude_b;
  res.phase_deg = wrap_phase(res.fit.phase_rad) * 180.0 / std::numbers::pi;
  res.mean_subiterations = sub_count / static_cast<double>(tf.size());
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace aero::fluid::testing
