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
  SchemeParameters coarse_par = fine.parameters();
  if (par.coarse_pseudo_cfl > 0.0) coarse_par.pseudo_cfl = par.coarse_pseudo_cfl;
  for (std::size_t l = 1; l < nl; ++l) {
    transfer_.emplace_back(h.levels[l].from_finer);
    coarse_.push_back(std::make_unique<EulerSolver>(std::move(h.levels[l].grid), coarse_par, fine.free_stream_state()));
    const std::size_t n = coarse_.back()->state().size();
    forcing_[l].assign(n, 0.0);
    injected_[l].assign(n, 0.0);
  }
  un_.resize(nl);
  unm1_.resize(nl);
  gv_.resize(nl);
  for (std::size_t l = 1; l < nl; ++l) {
    un_[l].assign(forcing_[l].size(), 0.0);
    unm1_[l].assign(forcing_[l].size(), 0.0);
    gv_[l].assign(3 * coarse_[l - 1]->grid().points(), 0.0);
  }
}

void FasMultigrid::begin_step() {
  for (int l = 1; l < levels(); ++l) {
    const std::size_t ul = static_cast<std::size_t>(l);
    const EulerSolver& f = level(l - 1);
    EulerSolver& c = solver(l);
    transfer_[ul - 1].inject(f.level_n().data(), un_[ul].data(), kNumCons);
    transfer_[ul - 1].inject(f.level_nm1().data(), unm1_[ul].data(), kNumCons);
    c.restore_levels(un_[ul], unm1_[ul], fine_.has_previous_level());
  }
}

void FasMultigrid::move_grids(const std::vector<double>& fine_grid_velocity) {
  for (int l = 1; l < levels(); ++l) {
    const std::size_t ul = static_cast<std::size_t>(l);
    const EulerSolver& f = level(l - 1);
    EulerSolver& c = solver(l);
    const GridTransfer& t = transfer_[ul - 1];
    t.inject(f.grid().xyz.data(), c.mutable_grid().xyz.data(), 3);
    if (fine_grid_velocity.empty()) {
      c.update_metrics();
      continue;
    }
    t.inject((l == 1 ? fine_grid_velocity : gv_[ul - 1]).data(), gv_[ul].data(), 3);
    c.update_metrics(gv_[ul]);
  }
}

double FasMultigrid::subiteration_cycle(double dt, double dtau) {
  double fine_residual = 0.0;
  cycle(0, Pseudo{0.0, dt, dtau, fine_.step_phi()}, true, fine_residual);
  return fine_residual;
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
  for (const auto* set : {&injected_, &un_, &unm1_, &gv_})
    for (const auto& v : *set) b += v.capacity() * sizeof(double);
  return b;
}

void FasMultigrid::add_forcing(int l, std::vector<double>& r) const {
  if (l == 0) return;
  const std::vector<double>& p = forcing_[static_cast<std::size_t>(l)];
  const std::size_t n = r.size();
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q) r[q] += p[q];
}

double FasMultigrid::smooth(int l, const Pseudo& ps) {
  EulerSolver& s = solver(l);
  s.compute_residual(ps.dt, ps.phi);
  // R + P; the boundary rows are zeroed by the row scale (boundary nodes hold Delta U = 0).
  add_forcing(l, s.mutable_residual());
  const double res = s.implicit_side(ps.cfl, ps.dtau, ps.phi);
  s.update(ps.cfl == 0.0);  // subiterations: with the safety net of SchemeParameters::update_limit
  s.apply_boundary_conditions();
  s.check_positivity();
  return res;
}

void FasMultigrid::cycle(int l, const Pseudo& ps, bool first, double& fine_residual) {
  const bool coarsest = l + 1 == levels();
  const int pre = coarsest ? par_.coarsest_smoothing : par_.pre_smoothing;
  for (int s = 0; s < pre; ++s) {
    const double r = smooth(l, ps);
    if (first && s == 0) fine_residual = r;
  }
  if (coarsest) return;
  EulerSolver& f = solver(l);
  EulerSolver& c = solver(l + 1);
  const GridTransfer& t = transfer_[static_cast<std::size_t>(l)];
  std::vector<double>& P = forcing_[static_cast<std::size_t>(l) + 1];
  std::vector<double>& Ubar = injected_[static_cast<std::size_t>(l) + 1];
  // P_{l+1} = I_r (R_l + P_l) - R_{l+1}(I U_l)
  f.compute_residual(ps.dt, ps.phi);
  std::vector<double>& rf = f.mutable_residual();
  add_forcing(l, rf);
  t.restrict_sum(rf.data(), P.data(), kNumCons);
  t.inject(f.state().data(), c.state().data(), kNumCons);
  c.apply_boundary_conditions();
  std::copy(c.state().begin(), c.state().end(), Ubar.begin());
  c.compute_residual(ps.dt, ps.phi);
  {
    const std::vector<double>& rc = c.residual();
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) P[q] -= rc[q];
  }
  for (int g = 0; g < par_.cycle_index; ++g) cycle(l + 1, ps, false, fine_residual);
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
  for (int s = 0; s < par_.post_smoothing; ++s) smooth(l, ps);
}

double FasMultigrid::steady_cycle(double cfl) {
  double fine_residual = 0.0;
  cycle(0, Pseudo{cfl, 0.0, 0.0, 0.0}, true, fine_residual);
  return fine_residual;
}

}  // namespace aero::fluid
