// Benchmark (not a test) of the fluid solver on MPI ranks (docs/fluid.md, "Parallel (MPI)");
// scripts/bench_fluid_mpi.sh runs it.
//
//   fluid_mpi_bench run NI NJ NK SUBITERATIONS [OVERLAP [owned|all]]
//                                                   (alone: one block, OpenMP threads of
//                                                    OMP_NUM_THREADS; under mpirun: one block a rank,
//                                                    OVERLAP layers (default 2), the line passes
//                                                    along the lines through owned nodes or all)
//       the steady flow start (free stream at M 0.87, alpha 1 deg, 30 steady iterations), then
//       SUBITERATIONS subiterations of the coupled step (dt = 0.30, dual-time bound CFL_tau 20)
//       on the bending-deformed delta wing grid NI x NJ x NK; prints the wall time per
//       subiteration (the slowest rank) and the process CPU time per subiteration (all ranks
//       and threads), the halo messages and bytes a rank sends per
//       subiteration (largest and mean over the ranks) and the reductions per subiteration.
//   fluid_mpi_bench model NI NJ NK RANKS LATENCY_S BANDWIDTH_B_S T1_S_PER_SUBITERATION
//       the decomposition of that grid into RANKS blocks (decompose(), no MPI) and the model of
//       one subiteration on RANKS ranks: compute time T1 x (the slowest rank's work / whole grid:
//       its extended box when every line is computed, its line_work() when only the lines
//       through owned nodes are), plus per exchange max over ranks of (messages x LATENCY +
//       bytes / BANDWIDTH), plus the reductions at LATENCY x log2(RANKS) each, plus rank 0's
//       gathers (messages one after the other: slot planes each subiteration and each commit, a
//       step of 15 subiterations); for 3 and 2 overlap layers (and the whole-state commit
//       gather of the code before, for comparison).
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/mpi/mpi_block_exchange.hpp"
#include "tests/fluid/bending_motion.hpp"
#include "tests/fluid/delta_case.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;
/// Allreduce-type calls per factored subiteration on a block: the residual RMS (scale_residual),
/// the update norms (sum and max) and the positivity check (max).
constexpr int kReductionsPerSubiteration = 4;

DeltaWingGridSpec spec(int ni, int nj, int nk) {
  DeltaWingGridSpec s = testing::coarse_delta_spec();
  s.n = {ni, nj, nk};
  // The case files' wing-point counts for the medium and baseline grids (coarse otherwise).
  if (ni >= 141) {
    s.surface.n_chord = 61;
    s.surface.n_span = 61;
    s.wall_spacing = 5e-5;
  } else if (ni >= 71) {
    s.surface.n_chord = 31;
    s.surface.n_span = 29;
    s.wall_spacing = 1e-3;
  }
  return s;
}

/// Messages and bytes one exchange of 5 values per node costs rank b of `dec` (what it sends).
void exchange_cost(const BlockDecomposition& dec, int b, long& messages, double& bytes) {
  messages = 0;
  bytes = 0.0;
  const IndexBox own = dec.owned(b);
  for (int s = 0; s < dec.blocks(); ++s) {
    if (s == b) continue;
    const IndexBox out = intersect(dec.extended(s), own);
    if (out.empty()) continue;
    ++messages;
    bytes += 8.0 * kNumCons * static_cast<double>(out.points());
  }
}

int run(int ni, int nj, int nk, int subits, bool mpi, int overlap, EulerSolver::BlockLines lines) {
  int rank = 0, size = 1;
  if (mpi) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  const DeltaWingGridSpec sp = spec(ni, nj, nk);
  const StructuredGrid g = make_delta_wing_grid(sp);
  const WingPlane w = testing::wing_plane(sp);
  SchemeParameters par;
  par.pseudo_cfl = 20.0;
  const FreeStream fs{0.87, std::acos(-1.0) / 180.0};
  const BlockDecomposition dec = decompose(g, size, {0, 0, 0}, overlap);
  std::optional<MpiBlockExchange> ex;
  if (mpi) ex.emplace(MPI_COMM_WORLD, dec);
  const IndexBox box = dec.extended(rank);
  EulerSolver s(mpi ? block_grid(g, box) : g, par, fs);
  if (mpi) s.set_block(block_placement(dec, rank), &*ex, lines);
  s.apply_boundary_conditions();
  for (int it = 0; it < 30; ++it) s.steady_iteration(10.0);
  s.set_time_levels_from_state();
  std::optional<DeformingGridFlow> flow;
  if (mpi)
    flow.emplace(std::move(s), AlgebraicGridMotion(g, w, kRootChordM), 0.30, box);
  else
    flow.emplace(std::move(s), AlgebraicGridMotion(g, w, kRootChordM), 0.30);
  flow->begin_step();
  flow->move_grid(testing::bending(g, w, 0.004));
  flow->subiteration(0.30);  // warm-up
  if (mpi) {
    ex->reset_counters();
    MPI_Barrier(MPI_COMM_WORLD);
  }
  const double t0 = mpi ? MPI_Wtime() : omp_get_wtime();
  const std::clock_t c0 = std::clock();  // process time, all threads
  for (int p = 0; p < subits; ++p) flow->subiteration(0.30);
  double t = (mpi ? MPI_Wtime() : omp_get_wtime()) - t0;
  double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  if (mpi) MPI_Allreduce(MPI_IN_PLACE, &cpu, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  double msgs = 0, bytes = 0, msgs_mean = 0, bytes_mean = 0, exchanges = 0, reductions = 0;
  if (mpi) {
    MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    const auto& c = ex->counters();
    double v[4] = {static_cast<double>(c.messages) / subits, static_cast<double>(c.bytes) / subits,
                   static_cast<double>(c.exchanges) / subits, static_cast<double>(c.reductions) / subits};
    double mx[4], sm[4];
    MPI_Allreduce(v, mx, 4, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(v, sm, 4, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    msgs = mx[0];
    bytes = mx[1];
    exchanges = mx[2];
    reductions = mx[3];
    msgs_mean = sm[0] / size;
    bytes_mean = sm[1] / size;
  }
  if (rank == 0) {
    std::printf("grid %dx%dx%d, %d rank(s) x %d thread(s), decomposition %s, %s\n", ni, nj, nk, size, omp_get_max_threads(),
                dec.describe().c_str(), lines == EulerSolver::BlockLines::all ? "every line of the extended box" : "the lines through owned nodes");
    std::printf("wall per subiteration %.4f s (%d subiterations, slowest rank)\n", t / subits, subits);
    // Process time: what the ranks and threads ran on a core, waiting in MPI included (a rank
    // polls, or yields and polls again); over the wall time, the cores the run had.
    std::printf("CPU per subiteration %.4f s (process time of all ranks and threads)\n", cpu / subits);
    if (mpi)
      std::printf("per subiteration and rank: %.1f exchanges, %.1f reductions, messages max %.1f mean %.1f, bytes max %.0f mean %.0f\n",
                  exchanges, reductions, msgs, msgs_mean, bytes, bytes_mean);
  }
  return 0;
}

/// Rank 0's gathers (coupled mode, fluid_node/coupled_bus.cpp): the messages rank 0 receives,
/// one after the other, and their bytes, for the nodes of `region` (ncomp values a node).
void gather_cost(const BlockDecomposition& dec, const IndexBox& region, int ncomp, long& messages, double& bytes) {
  messages = 0;
  bytes = 0.0;
  for (int s = 1; s < dec.blocks(); ++s) {
    const IndexBox o = intersect(dec.owned(s), region);
    if (o.empty()) continue;
    ++messages;
    bytes += 8.0 * ncomp * static_cast<double>(o.points());
  }
}

/// Subiterations a step assumed for the commit's gather (the coupled case's steps take 10-20).
constexpr double kSubiterationsPerStep = 15.0;

int model(int ni, int nj, int nk, int ranks, double latency, double bandwidth, double t1) {
  const StructuredGrid g = make_delta_wing_grid(spec(ni, nj, nk));
  const Slot& sl = *g.slot;
  const IndexBox planes{{sl.i0, sl.j0, sl.k_lower}, {sl.i1, sl.j1, sl.k_lower + 1}};
  const IndexBox whole{{0, 0, 0}, {ni - 1, nj - 1, nk - 1}};
  std::printf("%dx%dx%d on %d ranks (T1 %.4g s a subiteration, latency %.3g s, bandwidth %.3g B/s):\n", ni, nj, nk, ranks, t1, latency,
              bandwidth);
  for (const int overlap : {3, 2}) {
    BlockDecomposition dec;
    try {
      dec = decompose(g, ranks, {0, 0, 0}, overlap);
    } catch (const std::invalid_argument& e) {
      std::printf("  %d layers: %s\n", overlap, e.what());
      continue;
    }
    double worst = 0.0;
    long msg_max = 0;
    double bytes_max = 0.0, bytes_sum = 0.0;
    for (int b = 0; b < dec.blocks(); ++b) {
      long m = 0;
      double by = 0.0;
      exchange_cost(dec, b, m, by);
      worst = std::max(worst, static_cast<double>(m) * latency + by / bandwidth);
      msg_max = std::max(msg_max, m);
      bytes_max = std::max(bytes_max, by);
      bytes_sum += by;
    }
    const double work = dec.work_imbalance();
    const double compute = t1 * work / ranks;
    const double reductions = kReductionsPerSubiteration * latency * std::ceil(std::log2(std::max(2, ranks)));
    // Rank 0's gathers: the two slot planes after every subiteration (the pressure jump it
    // publishes) and at every commit (the forces), a step being kSubiterationsPerStep
    // subiterations; for comparison the whole state's gather at every commit (the code before).
    long pm = 0, wm = 0;
    double pb = 0.0, wb = 0.0;
    gather_cost(dec, planes, kNumCons, pm, pb);
    gather_cost(dec, whole, kNumCons, wm, wb);
    const double plane_gather = static_cast<double>(pm) * latency + pb / bandwidth;
    const double commit_gather = plane_gather / kSubiterationsPerStep;
    const double whole_gather = (static_cast<double>(wm) * latency + wb / bandwidth) / kSubiterationsPerStep;
    const double tp = compute + worst + reductions + plane_gather + commit_gather;
    std::printf("  %d layers%s: %s\n", overlap, overlap == kBlockOverlap ? " (now)" : "", dec.describe().c_str());
    std::printf("    per subiteration: work %.2f x the mean block, compute %.3e s, exchange %.3e s (max %ld messages, %.0f bytes a rank; "
                "mean %.0f bytes), reductions %.3e s, slot-plane gathers %.3e s (%ld messages, %.0f bytes each subiteration and "
                "commit); speed-up %.1f, efficiency %.1f %%\n",
                work, compute, worst, msg_max, bytes_max, bytes_sum / ranks, reductions, plane_gather + commit_gather, pm, pb, t1 / tp,
                100.0 * t1 / (ranks * tp));
    std::printf("    (the whole state gathered at every commit instead: %ld messages, %.0f bytes a step, %.3e s a subiteration; "
                "efficiency %.1f %%)\n",
                wm, wb, whole_gather, 100.0 * t1 / (ranks * (tp - commit_gather + whole_gather)));
  }
  return 0;
}

}  // namespace
}  // namespace aero::fluid

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "run" && argc >= 6 && argc <= 8) {
    const bool mpi = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr;
    if (mpi) MPI_Init(&argc, &argv);
    const int overlap = argc > 6 ? std::atoi(argv[6]) : aero::fluid::kBlockOverlap;
    const auto lines = argc > 7 && std::string(argv[7]) == "all" ? aero::fluid::EulerSolver::BlockLines::all
                                                                 : aero::fluid::EulerSolver::BlockLines::owned;
    const int rc = aero::fluid::run(std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), mpi, overlap, lines);
    if (mpi) MPI_Finalize();
    return rc;
  }
  if (mode == "model" && argc == 9)
    return aero::fluid::model(std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), std::atof(argv[6]),
                              std::atof(argv[7]), std::atof(argv[8]));
  std::fprintf(stderr,
               "usage: fluid_mpi_bench run NI NJ NK SUBITERATIONS [OVERLAP [owned|all]] | model NI NJ NK RANKS LATENCY_S BANDWIDTH_B_S T1_S\n");
  return 2;
}
