#include "fluid_node/core/multigrid.hpp"

#include <stdexcept>

namespace aero::fluid {

FasMultigrid::FasMultigrid(EulerSolver& fine, MultigridParameters par) : fine_(fine), par_(par) {
  if (fine.block_exchange())
    throw std::invalid_argument("fluid: multigrid runs on a whole grid (one block) only, not on a block of a decomposed grid");
  if (par.pre_smoothing < 1 || par.post_smoothing < 0 || par.coarsest_smoothing < 1 || par.cycle_index < 1 || par.cycle_index > 2)
    throw std::invalid_argument(
        "fluid: multigrid needs pre_smoothing >= 1, post_smoothing >= 0, coarsest_smoothing >= 1 and cycle_index 1 (V) or 2 (W)");
  GridHierarchy h = make_grid_hierarchy(fine.grid(), par.levels, par.rule);
  const std::size_t nl = h.levels.size();
  forcing_.resize(nl);
  injected_.resize(nl);
  for (std::size_t l = 1; l < nl; ++l) {
    transfer_.emplace_back(h.levels[l].from_finer);
    coarse_.push_back(std::make_unique<EulerSolver>(std::move(h.levels[l].grid), fine.parameters(), fine.free_stream_state()));
    const std::size_t n = coarse_.back()->state().size();
    forcing_[l].assign(n, 0.0);
    injected_[l].assign(n, 0.0);
  }
}

double FasMultigrid::work_units_per_cycle() const {
  // Visits of level l per cycle: cycle_index^l (V: 1 each, W: 1, 2, 4, ...).
  const double n0 = static_cast<double>(fine_.grid().points());
  double w = 0.0, visits = 1.0;
  for (int l = 0; l < levels(); ++l) {
    const double frac = static_cast<double>(level(l).grid().points()) / n0;
    const int steps = l + 1 == levels() ? par_.coarsest_smoothing : par_.pre_smoothing + par_.post_smoothing;
    w += visits * steps * frac;
    visits *= par_.cycle_index;
  }
  return w;
}

std::size_t FasMultigrid::bytes_allocated() const {
  std::size_t b = 0;
  for (const auto& s : coarse_) b += s->bytes_allocated();
  for (const auto& v : forcing_) b += v.capacity() * sizeof(double);
  for (const auto& v : injected_) b += v.capacity() * sizeof(double);
  return b;
}

double FasMultigrid::smooth(int l, double cfl) {
  EulerSolver& s = solver(l);
  s.compute_residual(0.0, 0.0);
  if (l > 0) {
    // R + P; the boundary rows are zeroed by the row scale (boundary nodes hold Delta U = 0).
    std::vector<double>& r = s.mutable_residual();
    const std::vector<double>& p = forcing_[static_cast<std::size_t>(l)];
    const std::size_t n = r.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) r[q] += p[q];
  }
  const double res = s.implicit_side(cfl, 0.0, 0.0);
  s.update();
  s.apply_boundary_conditions();
  s.check_positivity();
  return res;
}

void FasMultigrid::cycle(int l, double cfl, bool first, double& fine_residual) {
  const bool coarsest = l + 1 == levels();
  const int pre = coarsest ? par_.coarsest_smoothing : par_.pre_smoothing;
  for (int s = 0; s < pre; ++s) {
    const double r = smooth(l, cfl);
    if (first && s == 0) fine_residual = r;
  }
  if (coarsest) return;
  EulerSolver& f = solver(l);
  EulerSolver& c = solver(l + 1);
  const GridTransfer& t = transfer_[static_cast<std::size_t>(l)];
  std::vector<double>& P = forcing_[static_cast<std::size_t>(l) + 1];
  std::vector<double>& Ubar = injected_[static_cast<std::size_t>(l) + 1];
  // P_{l+1} = I_r (R_l + P_l) - R_{l+1}(I U_l)
  f.compute_residual(0.0, 0.0);
  std::vector<double>& rf = f.mutable_residual();
  if (l > 0) {
    const std::vector<double>& pf = forcing_[static_cast<std::size_t>(l)];
    const std::size_t n = rf.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) rf[q] += pf[q];
  }
  t.restrict_sum(rf.data(), P.data(), kNumCons);
  t.inject(f.state().data(), c.state().data(), kNumCons);
  c.apply_boundary_conditions();
  std::copy(c.state().begin(), c.state().end(), Ubar.begin());
  c.compute_residual(0.0, 0.0);
  {
    const std::vector<double>& rc = c.residual();
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) P[q] -= rc[q];
  }
  for (int g = 0; g < par_.cycle_index; ++g) cycle(l + 1, cfl, false, fine_residual);
  // U_l += I_p (U_{l+1} - I U_l), then the boundary conditions of level l.
  {
    const std::vector<double>& uc = c.state();
    const std::size_t n = Ubar.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) Ubar[q] = uc[q] - Ubar[q];
  }
  t.prolong_add(Ubar.data(), f.state().data(), kNumCons);
  f.apply_boundary_conditions();
  f.check_positivity();
  for (int s = 0; s < par_.post_smoothing; ++s) smooth(l, cfl);
}

double FasMultigrid::steady_cycle(double cfl) {
  double fine_residual = 0.0;
  cycle(0, cfl, true, fine_residual);
  return fine_residual;
}

}  // namespace aero::fluid
