#include "fluid_node/core/euler_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fluid_node/core/diagonal_sweep.hpp"
#include "fluid_node/core/euler_kernels.hpp"
#include "fluid_node/core/flux_difference.hpp"

namespace aero::fluid {

constexpr int NC = kNumCons;

EulerSolver::EulerSolver(StructuredGrid grid, SchemeParameters par, FreeStream fs)
    : grid_(std::move(grid)), par_(par), fs_(fs) {
  grid_.validate();
  const std::size_t np = grid_.points();
  U_.assign(NC * np, 0.0);
  Un_.assign(NC * np, 0.0);
  Unm1_.assign(NC * np, 0.0);
  R_.assign(NC * np, 0.0);
  hJ_.assign(np, 0.0);
  bc_.assign(np, 0);
  owned_.assign(np, 1);
  placement_.global_n = grid_.n;
  placement_.owned = {{0, 0, 0}, {grid_.n[0] - 1, grid_.n[1] - 1, grid_.n[2] - 1}};
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        const std::array<int, 3> q{i, j, k};
        bool face = false;
        for (int d = 0; d < 3; ++d)
          if (!grid_.periodic[static_cast<std::size_t>(d)] &&
              (q[static_cast<std::size_t>(d)] == 0 || q[static_cast<std::size_t>(d)] == grid_.n[static_cast<std::size_t>(d)] - 1))
            face = true;
        if (grid_.cut(i, j) && (k == grid_.slot->k_lower || k == grid_.slot->k_lower + 1)) face = true;
        bc_[grid_.index(i, j, k)] = face ? 1 : 0;
      }
  for (int d = 0; d < 3; ++d) lines_[static_cast<std::size_t>(d)] = make_line_bundles(grid_, d);
  update_metrics();
  ensure_scratch();
  set_uniform(fs_.state(par_.gamma));
}

void EulerSolver::ensure_scratch() {
  const int nt = omp_get_max_threads();
  if (static_cast<int>(scratch_.size()) >= nt) return;
  std::size_t packs = 0;
  for (const auto& l : lines_) {
    packs = std::max({packs, flux_difference_packs(l.max_segment), diagonal_sweep_packs(l.max_segment)});
  }
  scratch_.resize(static_cast<std::size_t>(nt));
  for (auto& w : scratch_) w.assign(packs, LanePack{});
}

void EulerSolver::update_metrics(const std::vector<double>& grid_velocity) {
  compute_metrics(grid_, grid_velocity, metrics_, metric_ws_);
}

void EulerSolver::set_block(const BlockPlacement& placement, BlockExchange* exchange, BlockLines lines) {
  const IndexBox& o = placement.owned;
  for (std::size_t d = 0; d < 3; ++d)
    if (o.lo[d] < 0 || o.hi[d] >= grid_.n[d] || o.lo[d] > o.hi[d] || placement.offset[d] < 0 ||
        placement.offset[d] + grid_.n[d] > placement.global_n[d])
      throw std::invalid_argument("fluid: the block placement does not fit the block's grid");
  placement_ = placement;
  exchange_ = exchange;
  // Every node the block does not own is a boundary node of the implicit operator (Delta U = 0:
  // its value, the owner's, is boundary data lagged by one subiteration), so each owned line's
  // implicit solve ends at the block boundary, and a line through no owned node carries nothing:
  // only the lines through owned nodes are kept.
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        const std::size_t p = grid_.index(i, j, k);
        owned_[p] = o.contains(i, j, k) ? 1 : 0;
        if (!owned_[p]) bc_[p] = 1;
      }
  for (int d = 0; d < 3; ++d) lines_[static_cast<std::size_t>(d)] = make_line_bundles(grid_, d, lines == BlockLines::all ? nullptr : &o);
}

void EulerSolver::set_uniform(const Primitive& q) {
  double u[NC];
  to_conserved(q, par_.gamma, u);
  for (std::size_t p = 0; p < grid_.points(); ++p)
    for (int c = 0; c < NC; ++c) U_[NC * p + static_cast<std::size_t>(c)] = u[c];
  Un_ = U_;
  Unm1_ = U_;
  have_previous_level_ = false;
}

void EulerSolver::set_time_levels_from_state() {
  std::copy(U_.begin(), U_.end(), Un_.begin());
  std::copy(U_.begin(), U_.end(), Unm1_.begin());
  have_previous_level_ = false;
}

void EulerSolver::restore_levels(const std::vector<double>& un, const std::vector<double>& unm1, bool have_previous) {
  if (un.size() != Un_.size() || unm1.size() != Unm1_.size())
    throw std::invalid_argument("fluid: restored time levels do not match the grid (" + std::to_string(un.size()) +
                                " values for " + std::to_string(Un_.size()) + ")");
  std::copy(un.begin(), un.end(), Un_.begin());
  std::copy(unm1.begin(), unm1.end(), Unm1_.begin());
  std::copy(un.begin(), un.end(), U_.begin());
  have_previous_level_ = have_previous;
}

void EulerSolver::begin_step() {
  if (!(par_.extrapolate_first_iterate && have_previous_level_)) {
    std::copy(Un_.begin(), Un_.end(), U_.begin());
    return;
  }
  // U^{p=1} = 2 U^n - U^{n-1}: linear extrapolation in time, an O(dt^2) first error instead of
  // O(dt). The converged answer is that of Eq. 3 whatever the first iterate; a node whose
  // extrapolated density or pressure is not positive starts from U^n.
  const std::size_t np = grid_.points();
  const double gamma = par_.gamma;
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < np; ++p) {
    double* u = U_.data() + NC * p;
    const double* a = Un_.data() + NC * p;
    const double* b = Unm1_.data() + NC * p;
    for (int c = 0; c < NC; ++c) u[c] = 2.0 * a[c] - b[c];
    if (!(u[kRho] > 0.0) || !(pressure(u, gamma) > 0.0))
      for (int c = 0; c < NC; ++c) u[c] = a[c];
  }
}

void EulerSolver::commit() {
  std::swap(Unm1_, Un_);
  std::copy(U_.begin(), U_.end(), Un_.begin());
  have_previous_level_ = true;
}

std::size_t EulerSolver::bytes_allocated() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t s = b(grid_.xyz) + b(metrics_.by_component) + b(metric_ws_.ext) + b(metric_ws_.p1) + b(metric_ws_.p2) + b(U_) +
                  b(Un_) + b(Unm1_) + b(R_) + b(hJ_) + b(bc_);
  for (const auto& l : lines_) s += b(l.bundles);
  for (const auto& w : scratch_) s += b(w);
  return s + krylov_.bytes_allocated();
}

// ---------------------------------------------------------------------------------------------
// Right-hand side of Eq. 3 (flux_difference.hpp). The xi and eta lines of a k-plane lie in it, so
// the passes run plane by plane: the xi pass writes the time terms with its flux difference, the
// eta pass adds its own while the plane's state and residual are still in cache; then the zeta
// pass adds the third direction.

template <class BundleKernel>
void EulerSolver::for_each_bundle(int d, BundleKernel&& kernel) {
  ensure_scratch();
  const LineBundles& lb = lines_[static_cast<std::size_t>(d)];
  // Each thread takes a contiguous range of bundles with an equal share of the nodes (a split by
  // count would give the thread with the cut zeta lines 13 % more work on the medium grid); the
  // ranges depend only on the thread count, so runs repeat bitwise.
#pragma omp parallel
  {
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads()), t = static_cast<std::size_t>(omp_get_thread_num());
    const auto& wb = lb.work_before;
    const std::size_t total = wb.back();
    auto first = [&](std::size_t share) {
      return static_cast<std::size_t>(std::lower_bound(wb.begin(), wb.end() - 1, total * share / nt) - wb.begin());
    };
    const std::size_t lo = first(t), hi = t + 1 == nt ? lb.bundles.size() : first(t + 1);
    LanePack* work = scratch_[t].data();
    for (std::size_t i = lo; i < hi; ++i) kernel(lb.bundles[i], work);
  }
}

template <class PlaneKernel>
void EulerSolver::for_each_plane(PlaneKernel&& kernel) {
  ensure_scratch();
  const int nk = grid_.n[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nk; ++k) kernel(k, scratch_[static_cast<std::size_t>(omp_get_thread_num())].data());
}

template <class BundleKernel>
void EulerSolver::for_bundles_of_plane(int d, int k, BundleKernel&& kernel) const {
  const LineBundles& lb = lines_[static_cast<std::size_t>(d)];
  for (int i = lb.row_begin[static_cast<std::size_t>(k)]; i < lb.row_begin[static_cast<std::size_t>(k) + 1]; ++i)
    kernel(lb.bundles[static_cast<std::size_t>(i)]);
}

FluxDifferenceArgs EulerSolver::flux_args(int d, double dt, double phi) {
  FluxDifferenceArgs a;
  a.stride = lines_[static_cast<std::size_t>(d)].stride;
  a.nd = grid_.n[static_cast<std::size_t>(d)];
  a.U = U_.data();
  a.m = metrics_.direction(d);
  a.gamma = par_.gamma;
  a.k2 = par_.k2;
  a.k4 = par_.k4;
  a.R = R_.data();
  if (d == 0) {
    a.time_terms = true;
    a.Un = Un_.data();
    a.Unm1 = Unm1_.data();
    a.jinv = metrics_.component(kJinv);
    a.gcl = metrics_.component(kGcl);
    a.ct = kernels::time_coefficients(dt, phi);
  }
  return a;
}

void EulerSolver::compute_residual(double dt, double phi) {
  const FluxDifferenceArgs ax = flux_args(0, dt, phi), ae = flux_args(1, dt, phi), az = flux_args(2, dt, phi);
  for_each_plane([&](int k, LanePack* work) {
    for_bundles_of_plane(0, k, [&](const LineBundle& b) { flux_difference(ax, b, work); });
    for_bundles_of_plane(1, k, [&](const LineBundle& b) { flux_difference(ae, b, work); });
  });
  for_each_bundle(2, [&az](const LineBundle& b, LanePack* work) { flux_difference(az, b, work); });
}

// ---------------------------------------------------------------------------------------------
// Row scale h J: -h J R is the right-hand side of the implicit operator.

void EulerSolver::scale_nodes(std::size_t p0, std::size_t p1, double cfl, double dtau, double phi, double& sum,
                              std::size_t& count) {
  const double* jinv = metrics_.component(kJinv);
  const DirectionMetrics m0 = metrics_.direction(0), m1 = metrics_.direction(1), m2 = metrics_.direction(2);
  const double phii = 1.0 / (1.0 + phi);
  const double gamma = par_.gamma;
  for (std::size_t p = p0; p < p1; ++p) {
    double* r = R_.data() + NC * p;
    if (bc_[p]) {
      for (int c = 0; c < NC; ++c) r[c] = 0.0;
      hJ_[p] = 0.0;
      continue;
    }
    const double J = 1.0 / jinv[p];
    if (owned_[p]) {
      sum += (J * r[kRho]) * (J * r[kRho]);
      ++count;
    }
    double hj;
    if (cfl > 0.0) {
      const double* u = U_.data() + NC * p;
      hj = cfl / (kernels::spectral_radius(u, m0.x[p], m0.y[p], m0.z[p], m0.t[p], gamma) +
                  kernels::spectral_radius(u, m1.x[p], m1.y[p], m1.z[p], m1.t[p], gamma) +
                  kernels::spectral_radius(u, m2.x[p], m2.y[p], m2.z[p], m2.t[p], gamma));
    } else if (par_.pseudo_cfl > 0.0) {
      const double* u = U_.data() + NC * p;
      const double ssum = kernels::spectral_radius(u, m0.x[p], m0.y[p], m0.z[p], m0.t[p], gamma) +
                          kernels::spectral_radius(u, m1.x[p], m1.y[p], m1.z[p], m1.t[p], gamma) +
                          kernels::spectral_radius(u, m2.x[p], m2.y[p], m2.z[p], m2.t[p], gamma);
      hj = pseudo_time_step(phii * dtau * J, ssum, par_.pseudo_cfl);
    } else {
      hj = phii * dtau * J;
    }
    hJ_[p] = hj;
    for (int c = 0; c < NC; ++c) r[c] *= -hj;
  }
}

double EulerSolver::residual_rms(double sum, std::size_t count) const {
  if (exchange_) {
    double v[2] = {sum, static_cast<double>(count)};
    exchange_->sum(v, 2);
    sum = v[0];
    count = static_cast<std::size_t>(v[1]);
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

double EulerSolver::scale_residual(double cfl, double dtau, double phi) {
  const std::size_t plane = static_cast<std::size_t>(grid_.n[0]) * static_cast<std::size_t>(grid_.n[1]);
  double sum = 0.0;
  std::size_t count = 0;
  const int nk = grid_.n[2];
#pragma omp parallel for schedule(static) reduction(+ \
                                                    : sum, count)
  for (int k = 0; k < nk; ++k) scale_nodes(plane * static_cast<std::size_t>(k), plane * static_cast<std::size_t>(k + 1), cfl, dtau, phi, sum, count);
  return residual_rms(sum, count);
}

// ---------------------------------------------------------------------------------------------
// Implicit side: one diagonalised factor per direction (diagonal_sweep.hpp).

DiagonalSweepArgs EulerSolver::sweep_args(int d) {
  DiagonalSweepArgs a;
  a.stride = lines_[static_cast<std::size_t>(d)].stride;
  a.U = U_.data();
  a.m = metrics_.direction(d);
  a.hJ = hJ_.data();
  a.gamma = par_.gamma;
  a.k2 = par_.k2;
  a.k4 = par_.k4;
  a.implicit_dissipation = par_.implicit_dissipation;
  a.R = R_.data();
  return a;
}

void EulerSolver::implicit_sweep(int d) {
  const DiagonalSweepArgs a = sweep_args(d);
  for_each_bundle(d, [&a](const LineBundle& b, LanePack* work) { diagonal_sweep(a, b, work); });
}

double EulerSolver::implicit_side(double cfl, double dtau, double phi) {
  // Plane by plane: the row scale of the plane's nodes, then its xi and eta factors (the xi and
  // eta lines of a k-plane lie in it, and the eta factor needs only the xi factor's result on its
  // own lines); then the zeta factor. The same order of factors as implicit_sweep(0), (1), (2).
  const std::size_t plane = static_cast<std::size_t>(grid_.n[0]) * static_cast<std::size_t>(grid_.n[1]);
  const DiagonalSweepArgs ax = sweep_args(0), ae = sweep_args(1);
  double sum = 0.0;
  std::size_t count = 0;
  ensure_scratch();
  const int nk = grid_.n[2];
#pragma omp parallel for schedule(static) reduction(+ \
                                                    : sum, count)
  for (int k = 0; k < nk; ++k) {
    LanePack* work = scratch_[static_cast<std::size_t>(omp_get_thread_num())].data();
    scale_nodes(plane * static_cast<std::size_t>(k), plane * static_cast<std::size_t>(k + 1), cfl, dtau, phi, sum, count);
    for_bundles_of_plane(0, k, [&](const LineBundle& b) { diagonal_sweep(ax, b, work); });
    for_bundles_of_plane(1, k, [&](const LineBundle& b) { diagonal_sweep(ae, b, work); });
  }
  implicit_sweep(2);
  return residual_rms(sum, count);
}

void EulerSolver::update(bool limited_update) {
  const std::size_t np = grid_.points();
  const double f = limited_update ? par_.update_limit : 0.0, gamma = par_.gamma;
  double sum = 0.0, mx = 0.0, change = 0.0;
  std::size_t count = 0, limited = 0;
#pragma omp parallel for schedule(static) reduction(+                                            \
                                                    : sum, change, count, limited) reduction(max \
                                                                                             : mx)
  for (std::size_t p = 0; p < np; ++p) {
    if (bc_[p]) continue;  // a boundary node, or a node of another block (the exchange fills it)
    double* u = U_.data() + NC * p;
    double* du = R_.data() + NC * p;
    const double* un = Un_.data() + NC * p;
    if (f > 0.0) {
      // Safety net: an update that would lower rho or p by more than the fraction f in one
      // subiteration is scaled down (halved until it does not); converged subiterations
      // (Delta U -> 0) are never limited, so the converged answer is unchanged.
      const double rho0 = u[kRho], p0 = pressure(u, gamma);
      double alpha = 1.0;
      for (int tries = 0; tries < 30; ++tries) {
        double v[NC];
        for (int c = 0; c < NC; ++c) v[c] = u[c] + alpha * du[c];
        if (v[kRho] >= (1.0 - f) * rho0 && pressure(v, gamma) >= (1.0 - f) * p0) break;
        alpha *= 0.5;
      }
      if (alpha < 1.0) {
        for (int c = 0; c < NC; ++c) du[c] *= alpha;
        limited += owned_[p];
      }
    }
    double s2 = 0.0, c2 = 0.0;
    for (int c = 0; c < NC; ++c) {
      u[c] += du[c];
      s2 += du[c] * du[c];
      c2 += (u[c] - un[c]) * (u[c] - un[c]);
    }
    sum += s2;
    change += c2;
    mx = std::max(mx, s2);
    ++count;
  }
  if (exchange_) {
    double v[4] = {sum, change, static_cast<double>(count), static_cast<double>(limited)};
    exchange_->sum(v, 4);
    exchange_->max(&mx, 1);
    sum = v[0];
    change = v[1];
    count = static_cast<std::size_t>(v[2]);
    limited = static_cast<std::size_t>(v[3]);
  }
  const double n = count ? static_cast<double>(count) : 1.0;
  update_norm_ = {std::sqrt(sum / n), std::sqrt(mx), std::sqrt(change / n), limited};
}

double EulerSolver::directional_courant_numbers(double dt, std::array<CourantStatistics, 3>& out) const {
  const std::size_t np = grid_.points();
  const double* jinv = metrics_.component(kJinv);
  const std::array<DirectionMetrics, 3> md{metrics_.direction(0), metrics_.direction(1), metrics_.direction(2)};
  for (auto& o : out) o = {};
  std::size_t all3 = 0, count = 0;
  for (std::size_t p = 0; p < np; ++p) {
    if (bc_[p]) continue;
    const double* u = U_.data() + NC * p;
    const double J = 1.0 / jinv[p];
    bool above = true;
    for (int d = 0; d < 3; ++d) {
      const DirectionMetrics& m = md[static_cast<std::size_t>(d)];
      const double nu = dt * J * kernels::spectral_radius(u, m.x[p], m.y[p], m.z[p], m.t[p], par_.gamma);
      auto& o = out[static_cast<std::size_t>(d)];
      if (nu > o.max) {
        o.max = nu;
        o.at = p;
      }
      if (nu > 1.0) ++o.above_one;
      above = above && nu > 1.0;
    }
    all3 += above ? 1 : 0;
    ++count;
  }
  for (auto& o : out) o.fraction_above_one = count ? static_cast<double>(o.above_one) / static_cast<double>(count) : 0.0;
  return count ? static_cast<double>(all3) / static_cast<double>(count) : 0.0;
}

void EulerSolver::check_positivity() const {
  if (exchange_) {
    check_block_positivity();
    return;
  }
  const std::size_t np = grid_.points();
  std::size_t bad = np;
#pragma omp parallel for schedule(static) reduction(min \
                                                    : bad)
  for (std::size_t p = 0; p < np; ++p) {
    const double* u = U_.data() + NC * p;
    const double pr = pressure(u, par_.gamma);
    if (!(u[kRho] > 0.0) || !(pr > 0.0)) bad = std::min(bad, p);
  }
  if (bad == np) return;
  const int i = static_cast<int>(bad % static_cast<std::size_t>(grid_.n[0]));
  const int j = static_cast<int>((bad / static_cast<std::size_t>(grid_.n[0])) % static_cast<std::size_t>(grid_.n[1]));
  const int k = static_cast<int>(bad / (static_cast<std::size_t>(grid_.n[0]) * static_cast<std::size_t>(grid_.n[1])));
  const double* u = U_.data() + NC * bad;
  const double* x = grid_.xyz.data() + 3 * bad;
  std::ostringstream m;
  m << "fluid: non-positive " << (u[kRho] > 0.0 ? "pressure" : "density") << " at node (" << i << "," << j << "," << k
    << ") x = (" << x[0] << "," << x[1] << "," << x[2] << "): rho = " << u[kRho] << ", p = " << pressure(u, par_.gamma)
    << " (non-dimensional); reduce the CFL number or the time step";
  throw PositivityError(m.str());
}

void EulerSolver::check_block_positivity() const {
  // The first bad node in the global order over all blocks (the overlap holds the owners' values
  // after the boundary conditions, so a node seen by two blocks is the same node).
  const auto& gn = placement_.global_n;
  const auto& off = placement_.offset;
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const double none = static_cast<double>(gn[0]) * gn[1] * gn[2];
  double bad = none;
#pragma omp parallel for schedule(static) reduction(min \
                                                    : bad)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const double* u = U_.data() + NC * grid_.index(i, j, k);
        if (u[kRho] > 0.0 && pressure(u, par_.gamma) > 0.0) continue;
        const double g = static_cast<double>(i + off[0]) + gn[0] * (static_cast<double>(j + off[1]) + gn[1] * static_cast<double>(k + off[2]));
        bad = std::min(bad, g);
      }
  double neg = -bad;
  exchange_->max(&neg, 1);
  bad = -neg;
  if (bad == none) return;
  const auto g = static_cast<std::int64_t>(bad);
  const int gi = static_cast<int>(g % gn[0]), gj = static_cast<int>((g / gn[0]) % gn[1]), gk = static_cast<int>(g / (static_cast<std::int64_t>(gn[0]) * gn[1]));
  const int li = gi - off[0], lj = gj - off[1], lk = gk - off[2];
  const bool mine = placement_.owned.contains(li, lj, lk);
  double owner = mine ? placement_.rank : -1.0;
  exchange_->max(&owner, 1);
  std::ostringstream m;
  m << "fluid: non-positive ";
  if (mine) {
    const std::size_t p = grid_.index(li, lj, lk);
    const double* u = U_.data() + NC * p;
    const double* x = grid_.xyz.data() + 3 * p;
    m << (u[kRho] > 0.0 ? "pressure" : "density") << " at node (" << gi << "," << gj << "," << gk << ") x = (" << x[0] << "," << x[1]
      << "," << x[2] << "): rho = " << u[kRho] << ", p = " << pressure(u, par_.gamma) << " (non-dimensional)";
  } else {
    m << "density or pressure at node (" << gi << "," << gj << "," << gk << ")";
  }
  m << " on rank " << static_cast<int>(owner) << "; reduce the CFL number or the time step";
  throw PositivityError(m.str());
}

double EulerSolver::steady_iteration(double cfl) {
  compute_residual(0.0, 0.0);
  const double res = implicit_side(cfl, 0.0, 0.0);
  update();
  apply_boundary_conditions();
  check_positivity();
  return res;
}

double EulerSolver::subiteration(double dt, double dtau) {
  const double phi = step_phi();
  if (par_.subiteration_method == SubiterationMethod::gmres) {
    if (exchange_)
      throw std::invalid_argument(
          "fluid: subiteration_method = \"gmres\" runs on one block only (its Krylov vectors are not decomposed); "
          "use \"factored\" with several MPI ranks");
    return krylov_.subiteration(*this, dt, dtau, phi);
  }
  compute_residual(dt, phi);
  const double res = implicit_side(0.0, dtau, phi);
  update(true);
  apply_boundary_conditions();
  check_positivity();
  return res;
}

}  // namespace aero::fluid
