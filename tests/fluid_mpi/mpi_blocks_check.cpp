// The fluid solver on MPI ranks against the single-block solver (docs/fluid.md, "Parallel (MPI)"),
// coarse delta wing (41 x 31 x 45), one thread per rank.
//
//   fluid_mpi_check reference DIR       one process, no MPI: the single-block solver; writes DIR/reference.bin
//   mpirun -np N fluid_mpi_check compare DIR [PxQxR|auto [all|unsteady]]
//                                       the same cases on N blocks (all, or cases 2 and 3 only);
//                                       compares with DIR/reference.bin
//
// Cases (the claims of the overlapping-block method with lagged interface values):
//  1. steady, M 0.87, alpha 1 deg, CFL 10, both runs iterated until the density residual has
//     fallen 11 orders: C_L, C_D, C_m equal the single-block values to 1e-10 relative, the state to
//     1e-10 of its scale. What is left is each run's own convergence error: measured at 10 orders,
//     C_L 5.6e-11, C_m 2.5e-10 (C_m = -0.011 is a small difference of moments), state 4e-11, on 2
//     ranks (1627 iterations against 1545 on one block);
//  2. unsteady, from the single-block steady flow, two steps on a grid deformed by a bending shape
//     (tip 4 then 8 mm), dual-time bound CFL_tau 20, dt_s = dt: at dt = 0.03 c_r/U_inf with 10, 40
//     and 100 subiterations a step, and at the coupled case's dt = 0.30 (0.4 ms) with 20 and 80.
//     Both runs converge to the same fixed point of Eq. 3 (the owned nodes' equations are the
//     single block's): the difference falls with the subiterations (by more than 100 from 10 to
//     40 and from 40 to 100 at dt = 0.03, by more than 2 from 20 to 80 at dt = 0.30), and at dt =
//     0.03 with 100 subiterations the states agree to 1e-7 of their scale (measured 1.9e-8 on 2
//     ranks). The table printed is what the lag leaves, with each run's distance to the fixed
//     point estimated from its last two update norms (u_N rho / (1 - rho)): the difference is
//     within 3 x that estimate up to 40 subiterations, but 20 x it at 100 (3.2e-9 against
//     1.4e-10): the interface lag's slowest error mode contracts more slowly than the update
//     norm, dominated by faster modes, shows;
//  3. a uniform stream on the decomposed deforming grid stays uniform to 1e-12 (the GCL holds
//     block by block: the owned nodes' metrics are those of the whole grid).
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "tests/fluid/bending_motion.hpp"
#include "fluid_node/core/block_decomposition.hpp"
#include "tests/fluid/delta_case.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/mpi/mpi_block_exchange.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;
constexpr double kAlpha = 1.0 * std::numbers::pi / 180.0;
/// The unsteady runs: physical step (non-dimensional) and subiterations a step. dt = 0.30 is the
/// coupled case's 0.4 ms, where the subiterations contract by only 0.86-0.95 each (docs/fluid.md,
/// "Subiterations at the coupled time step"); at dt = 0.03 by 0.82, to about 1e-13 in 100.
struct UnsteadyRun {
  double dt;
  int subiterations;
};
const std::vector<UnsteadyRun> kDefaultRuns{{0.03, 10}, {0.03, 40}, {0.03, 100}, {0.30, 20}, {0.30, 80}};
/// The runs: the default list, or AERO_MPI_CHECK_RUNS="dt:N,dt:N,..." (measurements; the
/// assertions below hold for the default list).
std::vector<UnsteadyRun> runs_from_environment() {
  const char* e = std::getenv("AERO_MPI_CHECK_RUNS");
  if (!e) return kDefaultRuns;
  std::vector<UnsteadyRun> r;
  std::string s(e);
  for (std::size_t pos = 0; pos < s.size();) {
    const std::size_t end = std::min(s.find(',', pos), s.size()), colon = s.find(':', pos);
    r.push_back({std::stod(s.substr(pos, colon - pos)), std::stoi(s.substr(colon + 1, end - colon - 1))});
    pos = end + 1;
  }
  return r;
}
const std::vector<UnsteadyRun> kRuns = runs_from_environment();
/// Overlap layers of the blocks: the default, or AERO_MPI_CHECK_OVERLAP (measurements).
const int kOverlap = std::getenv("AERO_MPI_CHECK_OVERLAP") ? std::atoi(std::getenv("AERO_MPI_CHECK_OVERLAP")) : kBlockOverlap;
const bool kDefaultList = std::getenv("AERO_MPI_CHECK_RUNS") == nullptr;

SchemeParameters unsteady_scheme() {
  SchemeParameters p;
  p.pseudo_cfl = 20.0;
  return p;
}

/// The case's whole grid and what every rank shares.
struct Case {
  DeltaWingGridSpec spec = testing::coarse_delta_spec();
  StructuredGrid grid = make_delta_wing_grid(spec);
  WingPlane plane = testing::wing_plane(spec);
  std::vector<double> displacement(int step) const { return testing::bending(grid, plane, 0.004 * step); }
};

/// Steady iterations until the residual has fallen `orders` from the first one.
int steady(EulerSolver& s, double orders, int max_iterations, double& drop) {
  double r0 = 0.0;
  for (int it = 1; it <= max_iterations; ++it) {
    const double r = s.steady_iteration(10.0);
    if (it == 1) r0 = r;
    drop = std::log10(r0 / r);
    if (std::getenv("AERO_MPI_CHECK_VERBOSE") && it % 100 == 0) std::printf("  steady %d: drop %.3f\n", it, drop);
    if (drop >= orders) return it;
  }
  return max_iterations;
}

/// Two steps of `subits` subiterations on the deforming grid (dt_s = dt); returns the last two
/// update RMS of the second step.
std::array<double, 2> unsteady(DeformingGridFlow& flow, const Case& c, int subits) {
  std::array<double, 2> last{0.0, 0.0};
  for (int step = 1; step <= 2; ++step) {
    flow.begin_step();
    flow.move_grid(c.displacement(step));
    for (int p = 0; p < subits; ++p) {
      flow.subiteration(flow.dt());
      last = {last[1], flow.solver().last_update_norm().rms};
    }
    flow.commit();
  }
  return last;
}

double scale_of(const std::vector<double>& u) {
  double m = 0.0;
  for (double v : u) m = std::max(m, std::fabs(v));
  return m;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size() / kNumCons));
}

/// Distance of the last iterate from the step's fixed point, estimated from the last two update
/// norms u_{N-1}, u_N of a linearly converging iteration (contraction rho = u_N / u_{N-1}):
/// sum_{m > N} u_m = u_N rho / (1 - rho).
double distance_to_fixed_point(const std::array<double, 2>& u) {
  const double rho = std::min(u[1] / u[0], 0.999);
  return u[1] * rho / (1.0 - rho);
}

double relative(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

// ---- reference file: the single-block results ----
struct Reference {
  std::vector<double> steady_u;  // 5 per node
  double cl = 0, cd = 0, cm = 0, drop = 0;
  int iterations = 0;
  std::vector<std::vector<double>> unsteady_u;         // per entry of kRuns
  std::vector<std::array<double, 2>> unsteady_update;  // last two update RMS per entry
};

void write_vec(std::ofstream& f, const std::vector<double>& v) {
  const std::uint64_t n = v.size();
  f.write(reinterpret_cast<const char*>(&n), sizeof n);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
}
std::vector<double> read_vec(std::ifstream& f) {
  std::uint64_t n = 0;
  f.read(reinterpret_cast<char*>(&n), sizeof n);
  std::vector<double> v(n);
  f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  return v;
}

int run_reference(const std::string& dir) {
  const Case c;
  Reference r;
  EulerSolver s(c.grid, SchemeParameters{}, FreeStream{0.87, kAlpha});
  s.apply_boundary_conditions();
  r.iterations = steady(s, 11.0, 5000, r.drop);
  ForceReference fr;
  fr.area = slot_planform_area(c.grid);
  const ForceCoefficients f = integrate_forces(s, fr);
  r.cl = f.cl;
  r.cd = f.cd;
  r.cm = f.cm;
  r.steady_u = s.state();
  std::printf("single block: steady %d iterations, drop %.2f orders, C_L %.12f C_D %.12f C_m %.12f\n", r.iterations, r.drop, r.cl,
              r.cd, r.cm);
  for (const UnsteadyRun& run : kRuns) {
    EulerSolver u(c.grid, unsteady_scheme(), FreeStream{0.87, kAlpha});
    u.state() = r.steady_u;
    u.set_time_levels_from_state();
    DeformingGridFlow flow(std::move(u), AlgebraicGridMotion(c.grid, c.plane, kRootChordM), run.dt);
    r.unsteady_update.push_back(unsteady(flow, c, run.subiterations));
    r.unsteady_u.push_back(flow.solver().state());
    std::printf("single block: dt %.2f, 2 steps of %d subiterations, last update RMS %.3e\n", run.dt, run.subiterations,
                r.unsteady_update.back()[1]);
  }
  std::ofstream out(dir + "/reference.bin", std::ios::binary);
  write_vec(out, r.steady_u);
  write_vec(out, {r.cl, r.cd, r.cm, r.drop, static_cast<double>(r.iterations)});
  for (std::size_t i = 0; i < kRuns.size(); ++i) {
    write_vec(out, r.unsteady_u[i]);
    write_vec(out, {r.unsteady_update[i][0], r.unsteady_update[i][1]});
  }
  return out ? 0 : 1;
}

Reference read_reference(const std::string& dir) {
  std::ifstream f(dir + "/reference.bin", std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "fluid_mpi_check: cannot read %s/reference.bin (run the reference first)\n", dir.c_str());
    std::exit(2);
  }
  Reference r;
  r.steady_u = read_vec(f);
  const auto s = read_vec(f);
  r.cl = s.at(0);
  r.cd = s.at(1);
  r.cm = s.at(2);
  r.drop = s.at(3);
  r.iterations = static_cast<int>(s.at(4));
  for (std::size_t i = 0; i < kRuns.size(); ++i) {
    r.unsteady_u.push_back(read_vec(f));
    const auto u = read_vec(f);
    r.unsteady_update.push_back({u.at(0), u.at(1)});
  }
  return r;
}

/// One rank's block: solver on the extended box, with the exchange.
struct Block {
  const Case& c;
  BlockDecomposition dec;
  MpiBlockExchange ex;
  IndexBox box;
  StructuredGrid grid;
  Block(const Case& cs, const BlockDecomposition& d, int rank)
      : c(cs), dec(d), ex(MPI_COMM_WORLD, d), box(d.extended(rank)), grid(block_grid(cs.grid, box)) {}
  EulerSolver solver(const SchemeParameters& par) {
    EulerSolver s(grid, par, FreeStream{0.87, kAlpha});
    s.set_block(block_placement(dec, ex.rank()), &ex);
    return s;
  }
};

int failures = 0;
void expect(bool ok, int rank, const char* what) {
  if (rank == 0) std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}

int run_compare(const std::string& dir, const std::string& counts, bool with_steady) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Case c;
  Reference ref;
  if (rank == 0) ref = read_reference(dir);
  // The reference's steady flow is the unsteady runs' start: every rank needs its size.
  const BlockDecomposition dec = decompose(c.grid, size, parse_decomposition(counts), kOverlap);
  if (rank == 0) std::printf("%d ranks, decomposition %s\n", size, dec.describe().c_str());
  Block b(c, dec, rank);
  char line[512];

  // 1. Steady.
  if (with_steady) {  // NOLINT(readability-function-size)
    EulerSolver s = b.solver(SchemeParameters{});
    s.apply_boundary_conditions();
    double drop = 0.0;
    const int its = steady(s, 11.0, 5000, drop);
    std::vector<double> u;
    b.ex.gather_owned(s.state().data(), kNumCons, u);
    if (rank == 0) {
      EulerSolver whole(c.grid, SchemeParameters{}, FreeStream{0.87, kAlpha});
      whole.state() = u;
      ForceReference fr;
      fr.area = slot_planform_area(c.grid);
      const ForceCoefficients f = integrate_forces(whole, fr);
      const double du = max_difference(u, ref.steady_u) / scale_of(ref.steady_u);
      std::printf("steady: %d iterations (single block %d), drop %.2f orders; C_L %.12f C_D %.12f C_m %.12f\n", its, ref.iterations,
                  drop, f.cl, f.cd, f.cm);
      std::printf("steady: relative difference C_L %.2e C_D %.2e C_m %.2e, state %.2e\n", relative(f.cl, ref.cl), relative(f.cd, ref.cd),
                  relative(f.cm, ref.cm), du);
      std::snprintf(line, sizeof line, "steady: residual fell 11 orders (%.2f)", drop);
      expect(drop >= 11.0, rank, line);
      expect(relative(f.cl, ref.cl) < 1e-10 && relative(f.cd, ref.cd) < 1e-10 && relative(f.cm, ref.cm) < 1e-10, rank,
             "steady: C_L, C_D, C_m equal the single-block values to 1e-10 relative");
      expect(du < 1e-10, rank, "steady: the state equals the single-block state to 1e-10 of its scale");
    }
  }

  // 2. Unsteady, converged subiterations on the deforming grid, from the single-block steady flow.
  {
    std::vector<double> u0(kNumCons * b.grid.points());
    b.ex.scatter_extended(ref.steady_u.data(), kNumCons, u0.data());
    if (rank == 0)
      std::printf("unsteady: dt | subiterations | last update RMS, 1 block / %d blocks | RMS |U_N - U_1| | estimated "
                  "distance to the fixed point, both runs | max |U_N - U_1| / max |U_1|\n",
                  size);
    std::vector<double> rms_diff;
    for (std::size_t i = 0; i < kRuns.size(); ++i) {
      EulerSolver s = b.solver(unsteady_scheme());
      s.state() = u0;
      s.set_time_levels_from_state();
      DeformingGridFlow flow(std::move(s), AlgebraicGridMotion(c.grid, c.plane, kRootChordM), kRuns[i].dt, b.box);
      const std::array<double, 2> upd = unsteady(flow, c, kRuns[i].subiterations);
      std::vector<double> u;
      b.ex.gather_owned(flow.solver().state().data(), kNumCons, u);
      if (rank == 0) {
        const double dmax = max_difference(u, ref.unsteady_u[i]) / scale_of(ref.unsteady_u[i]);
        const double drms = rms_difference(u, ref.unsteady_u[i]);
        const double bound = distance_to_fixed_point(ref.unsteady_update[i]) + distance_to_fixed_point(upd);
        std::printf("unsteady: %.2f | %3d | %.3e / %.3e | %.3e | %.3e | %.3e\n", kRuns[i].dt, kRuns[i].subiterations,
                    ref.unsteady_update[i][1], upd[1], drms, bound, dmax);
        rms_diff.push_back(drms);
        if (kDefaultList && i == 2) {
          std::snprintf(line, sizeof line,
                        "unsteady dt 0.03, 100 subiterations: the state equals the single-block state to 1e-7 of its scale (%.2e)", dmax);
          expect(dmax < 1e-7, rank, line);
        }
      }
    }
    if (rank == 0 && kDefaultList) {
      // The subiterations remove the lag: more subiterations, a smaller difference (measured on
      // 2 ranks: 7.1e-4 -> 4.1e-6 -> 2.8e-9 at dt 0.03, 2.6e-4 -> 1.2e-5 at dt 0.30; on 3 ranks,
      // 3x1x1, whose thin i blocks converge more slowly at the coupled step: 3.3e-4 -> 2.7e-5).
      std::snprintf(line, sizeof line, "unsteady: the difference falls with the subiterations (dt 0.03: %.1e -> %.1e -> %.1e, 0.30: %.1e -> %.1e)",
                    rms_diff[0], rms_diff[1], rms_diff[2], rms_diff[3], rms_diff[4]);
      expect(rms_diff[1] < 0.01 * rms_diff[0] && rms_diff[2] < 1e-2 * rms_diff[1] && rms_diff[4] < 0.5 * rms_diff[3], rank, line);
    }
  }
  return failures;
}

/// Case 3 on a grid without the wing: the slot plane deforms as if it were the wing.
int run_free_stream(const std::string& counts) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  Case c;
  c.spec.with_wing = false;
  c.grid = make_delta_wing_grid(c.spec);
  const BlockDecomposition dec = decompose(c.grid, size, parse_decomposition(counts), kOverlap);
  Block b(c, dec, rank);
  EulerSolver s = b.solver(unsteady_scheme());
  const Primitive q = free_stream(0.87, kAlpha, 1.4);
  s.set_uniform(q);
  s.apply_boundary_conditions();
  double u_inf[kNumCons];
  to_conserved(q, 1.4, u_inf);
  DeformingGridFlow flow(std::move(s), AlgebraicGridMotion(c.grid, c.plane, kRootChordM), 0.30, b.box);
  double dev = 0.0;
  for (int step = 1; step <= 3; ++step) {
    flow.begin_step();
    flow.move_grid(testing::bending(c.grid, c.plane, 0.01 * step));
    for (int p = 0; p < 3; ++p) flow.subiteration(flow.dt());
    flow.commit();
    const auto& u = flow.solver().state();
    for (std::size_t p = 0; p < b.grid.points(); ++p)
      for (int k = 0; k < kNumCons; ++k) dev = std::max(dev, std::fabs(u[kNumCons * p + static_cast<std::size_t>(k)] - u_inf[k]));
  }
  b.ex.max(&dev, 1);
  char line[256];
  std::snprintf(line, sizeof line, "free stream on the decomposed deforming grid (3 steps, tip 10-30 mm): max |U - U_inf| = %.2e < 1e-12",
                dev);
  expect(dev < 1e-12, rank, line);
  return failures;
}

}  // namespace
}  // namespace aero::fluid

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fluid_mpi_check reference DIR | mpirun -np N fluid_mpi_check compare DIR [PxQxR|auto]\n");
    return 2;
  }
  const std::string mode = argv[1], dir = argv[2];
  if (mode == "reference") return aero::fluid::run_reference(dir);
  if (mode != "compare") {
    std::fprintf(stderr, "fluid_mpi_check: unknown mode '%s'\n", mode.c_str());
    return 2;
  }
  MPI_Init(&argc, &argv);
  int rc = 0;
  try {
    const std::string counts = argc > 3 ? argv[3] : "auto", cases = argc > 4 ? argv[4] : "all";
    if (cases != "all" && cases != "unsteady") throw std::invalid_argument("cases: all or unsteady, not '" + cases + "'");
    rc = aero::fluid::run_compare(dir, counts, cases == "all");
    rc = aero::fluid::run_free_stream(counts) || rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fluid_mpi_check: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  int any = rc ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
