// Development driver for the quasi-2D plunging plate (docs/fluid.md: Theodorsen table and the
// subiteration / dtau table). Prints the fitted lift amplitude and phase against Theodorsen.
//   fluid_explore_plate k=0.2 periods=4 steps=64 subits=3 ratio=0.25 tol=0 amp=0.1 mach=0.3
//                       nup=20 nc=41 ndown=40 nk=48 nspan=3 up=10 down=20 normal=10 wall=5e-3 print=0
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tests/fluid/plate_case.hpp"

using namespace aero::fluid;
using namespace aero::fluid::testing;

int main(int argc, char** argv) {
  PlungeCase pc;
  bool print = false;
  double steady_alpha_deg = 0.0;  // > 0: steady lift at this angle instead of the plunge
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "argument '%s' is not key=value\n", argv[a]);
      return 2;
    }
    const std::string key = s.substr(0, eq);
    const double v = std::atof(s.c_str() + eq + 1);
    if (key == "k") pc.k = v;
    else if (key == "periods") pc.periods = v;
    else if (key == "fit") pc.fit_periods = static_cast<int>(v);
    else if (key == "steps") pc.steps_per_period = static_cast<int>(v);
    else if (key == "subits") pc.subiterations = static_cast<int>(v);
    else if (key == "ratio") pc.dtau_ratio = v;
    else if (key == "tol") pc.tolerance = v;
    else if (key == "amp") pc.amplitude_b = v;
    else if (key == "mach") pc.mach = v;
    else if (key == "phi") pc.phi = v;
    else if (key == "nup") pc.grid.n_upstream = static_cast<int>(v);
    else if (key == "nc") pc.grid.n_chord = static_cast<int>(v);
    else if (key == "ndown") pc.grid.n_downstream = static_cast<int>(v);
    else if (key == "nk") pc.grid.n_normal = static_cast<int>(v);
    else if (key == "nspan") pc.grid.n_span = static_cast<int>(v);
    else if (key == "up") pc.grid.upstream = v;
    else if (key == "down") pc.grid.downstream = v;
    else if (key == "normal") pc.grid.normal = v;
    else if (key == "wall") pc.grid.wall_spacing = v;
    else if (key == "clust") pc.grid.chord_clustering = v;
    else if (key == "print") print = v != 0.0;
    else if (key == "trace") pc.trace_step = static_cast<int>(v);
    else if (key == "nodes") pc.trace_nodes = v != 0.0;
    else if (key == "steady") steady_alpha_deg = v;
    else {
      std::fprintf(stderr, "unknown key '%s'\n", key.c_str());
      return 2;
    }
  }
  if (steady_alpha_deg > 0.0) {
    const double a = steady_alpha_deg * std::numbers::pi / 180.0;
    EulerSolver s(make_plate_slot_grid(pc.grid), SchemeParameters{}, FreeStream{pc.mach, a});
    s.apply_boundary_conditions();
    ForceReference ref;
    ref.area = slot_planform_area(s.grid());
    double r0 = 0.0, r = 0.0;
    int it = 0;
    for (it = 1; it <= pc.subiterations; ++it) {
      r = s.steady_iteration(10.0);
      if (it == 1) r0 = r;
      if (r < 1e-8 * r0) break;
    }
    const double cl = integrate_forces(s, ref).cl, beta = std::sqrt(1.0 - pc.mach * pc.mach);
    std::printf("steady alpha %.2f deg M %.2f: C_L %.6f = %.4f x 2 pi alpha = %.4f x 2 pi alpha / beta (%d iterations, drop %.1f orders)\n",
                steady_alpha_deg, pc.mach, cl, cl / (2 * std::numbers::pi * a), cl * beta / (2 * std::numbers::pi * a), it,
                std::log10(r0 / r));
    return 0;
  }
  const PlungeResult r = run_plunge(pc);
  const auto th = plunge_lift_per_amplitude(pc.k);
  const double th_amp = std::abs(th), th_ph = std::arg(th) * 180.0 / std::numbers::pi;
  if (print)
    for (std::size_t n = 0; n < r.t.size(); ++n) std::printf("%.6f %.8e\n", r.t[n], r.cl[n]);
  std::printf("k %.3f M %.2f nodes %d steps/period %d subits %d (mean %.2f) dtau/dt %.3f: |C_L|/(h0/b) %.5f (Theodorsen %.5f, %+.2f%%), "
              "phase %.2f deg (Theodorsen %.2f, %+.2f deg), mean C_L %.2e, fit misfit %.2e, residual %.2e (drop %.2f orders per step), %.1f s\n",
              pc.k, pc.mach, r.nodes, pc.steps_per_period, pc.subiterations, r.mean_subiterations, pc.dtau_ratio,
              r.cl_per_amplitude, th_amp, 100.0 * (r.cl_per_amplitude / th_amp - 1.0), r.phase_deg, th_ph,
              wrap_phase((r.phase_deg - th_ph) * std::numbers::pi / 180.0) * 180.0 / std::numbers::pi, r.fit.mean,
              r.fit.rms_misfit, r.max_last_residual, r.mean_residual_drop, r.seconds);
  return 0;
}
