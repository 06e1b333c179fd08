#include "euler_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pentadiagonal.hpp"

namespace aero::fluid {
namespace {

constexpr int NC = kNumCons;

/// Transverse directions of line direction d, in increasing order.
inline void transverse(int d, int& ta, int& tb) {
  ta = d == 0 ? 1 : 0;
  tb = d == 2 ? 1 : 2;
}

/// Contravariant flux of direction d at one node (paper Eq. 1, Pulliam & Steger 1980):
///   F_hat = [rho U, rho u U + xi_x p, rho v U + xi_y p, rho w U + xi_z p, (rho E + p) U - xi_t p] / J
/// with U = xi_t + xi_x u + xi_y v + xi_z w (all metrics already divided by J).
/// Returns the spectral radius |U| + a |grad xi| / J.
inline double contravariant_flux(const double* u, const double* m, int d, double gamma, double* f, double& p_out) {
  const double rho = u[kRho], ir = 1.0 / rho;
  const double vx = u[kMomX] * ir, vy = u[kMomY] * ir, vz = u[kMomZ] * ir;
  const double p = (gamma - 1.0) * (u[kEnergy] - 0.5 * rho * (vx * vx + vy * vy + vz * vz));
  const double mx = m[3 * d], my = m[3 * d + 1], mz = m[3 * d + 2], mt = m[kXiT + d];
  const double uc = mt + mx * vx + my * vy + mz * vz;
  f[kRho] = rho * uc;
  f[kMomX] = u[kMomX] * uc + mx * p;
  f[kMomY] = u[kMomY] * uc + my * p;
  f[kMomZ] = u[kMomZ] * uc + mz * p;
  f[kEnergy] = (u[kEnergy] + p) * uc - mt * p;
  p_out = p;
  const double a = std::sqrt(gamma * std::abs(p) * ir);
  return std::abs(uc) + a * std::sqrt(mx * mx + my * my + mz * mz);
}

inline double spectral_radius(const double* u, const double* m, int d, double gamma) {
  const double rho = u[kRho], ir = 1.0 / rho;
  const double vx = u[kMomX] * ir, vy = u[kMomY] * ir, vz = u[kMomZ] * ir;
  const double p = (gamma - 1.0) * (u[kEnergy] - 0.5 * rho * (vx * vx + vy * vy + vz * vz));
  const double mx = m[3 * d], my = m[3 * d + 1], mz = m[3 * d + 2];
  const double uc = m[kXiT + d] + mx * vx + my * vy + mz * vz;
  return std::abs(uc) + std::sqrt(gamma * std::abs(p) * ir) * std::sqrt(mx * mx + my * my + mz * mz);
}

}  // namespace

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
  max_line_ = std::max({grid_.n[0], grid_.n[1], grid_.n[2]});
  update_metrics();
  ensure_scratch();
  set_uniform(fs_.state(par_.gamma));
}

void EulerSolver::ensure_scratch() {
  const int nt = omp_get_max_threads();
  if (static_cast<int>(scratch_.size()) >= nt) return;
  scratch_.resize(static_cast<std::size_t>(nt));
  const std::size_t L = static_cast<std::size_t>(max_line_) + 4;
  for (auto& s : scratch_) {
    s.u.assign(NC * L, 0.0);
    s.p.assign(L, 0.0);
    s.f.assign(NC * L, 0.0);
    s.dis.assign(NC * L, 0.0);
    s.sig.assign(L, 0.0);
    s.lam.assign(3 * L, 0.0);
    s.nu.assign(L, 0.0);
    s.w.assign(7 * L, 0.0);
    s.cp.assign(NC * L, 0.0);
    s.cm.assign(NC * L, 0.0);
    s.hj.assign(L, 0.0);
    s.band.assign(20 * L, 0.0);
  }
}

void EulerSolver::update_metrics(const std::vector<double>& grid_velocity) {
  compute_metrics(grid_, grid_velocity, metrics_, metric_ws_);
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

void EulerSolver::begin_step() { std::copy(Un_.begin(), Un_.end(), U_.begin()); }

void EulerSolver::commit() {
  std::swap(Unm1_, Un_);
  std::copy(U_.begin(), U_.end(), Un_.begin());
  have_previous_level_ = true;
}

std::size_t EulerSolver::bytes_allocated() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t s = b(grid_.xyz) + b(metrics_.m) + b(metric_ws_.ext) + b(metric_ws_.p1) + b(metric_ws_.p2) + b(U_) +
                  b(Un_) + b(Unm1_) + b(R_) + b(hJ_) + b(bc_);
  for (const auto& sc : scratch_)
    s += b(sc.u) + b(sc.p) + b(sc.f) + b(sc.dis) + b(sc.sig) + b(sc.lam) + b(sc.nu) + b(sc.w) + b(sc.cp) + b(sc.cm) +
         b(sc.hj) + b(sc.band);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Right-hand side of Eq. 3.

void EulerSolver::compute_residual(double dt) {
  const std::size_t np = grid_.points();
  const double phi = par_.phi;
  const double* m = metrics_.m.data();
  // Time terms: J^-1 [(1+phi) U^p - (1+2 phi) U^n + phi U^{n-1}] / dt - U^p GCL (paper Eq. 3).
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < np; ++p) {
    const double* mp = m + kNumMetric * p;
    for (int c = 0; c < NC; ++c) {
      const std::size_t q = NC * p + static_cast<std::size_t>(c);
      double r = -U_[q] * mp[kGcl];
      if (dt > 0.0) r += mp[kJinv] * ((1.0 + phi) * U_[q] - (1.0 + 2.0 * phi) * Un_[q] + phi * Unm1_[q]) / dt;
      R_[q] = r;
    }
  }
  for (int d = 0; d < 3; ++d)
    for_each_line_segment(d, [this, d](Scratch& s, std::size_t base, std::size_t stride, const Segment& seg) {
      flux_line(s, d, base, stride, seg);
    });
}

template <class LineKernel>
void EulerSolver::for_each_line_segment(int d, LineKernel&& kernel) {
  ensure_scratch();
  int ta, tb;
  transverse(d, ta, tb);
  const int na = grid_.n[static_cast<std::size_t>(ta)], nb = grid_.n[static_cast<std::size_t>(tb)];
  const std::size_t stride = d == 0 ? 1 : (d == 1 ? static_cast<std::size_t>(grid_.n[0])
                                                  : static_cast<std::size_t>(grid_.n[0]) * static_cast<std::size_t>(grid_.n[1]));
#pragma omp parallel for schedule(static)
  for (int line = 0; line < na * nb; ++line) {
    const int a = line % na, b = line / na;
    Scratch& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    std::array<Segment, 2> seg;
    const int nseg = grid_.segments(d, a, b, seg);
    const auto q0 = line_node(d, 0, a, b);
    const std::size_t base = grid_.index(q0[0], q0[1], q0[2]);
    for (int g = 0; g < nseg; ++g) kernel(s, base, stride, seg[static_cast<std::size_t>(g)]);
  }
}

// One line segment: central flux differences and JST dissipation added to R.
// Buffer position q = s - lo + 2 (two ghost nodes on each side).
void EulerSolver::flux_line(Scratch& s, int d, std::size_t base, std::size_t stride, const Segment& seg) {
  const int nd = grid_.n[static_cast<std::size_t>(d)];
  const int m = seg.hi - seg.lo + 1;
  const double gamma = par_.gamma, k2 = par_.k2, k4 = par_.k4;
  double* u = s.u.data();
  double* p = s.p.data();
  double* f = s.f.data();
  double* dis = s.dis.data();
  double* sig = s.sig.data();
  double* nu = s.nu.data();
  auto node = [&](int sidx) { return base + stride * static_cast<std::size_t>(sidx); };
  // Load states (periodic wrap, or linear extrapolation into two ghosts).
  for (int q = 0; q < m + 4; ++q) {
    int sidx = seg.lo - 2 + q;
    if (seg.periodic) sidx = (sidx % nd + nd) % nd;
    else if (sidx < seg.lo || sidx > seg.hi) continue;
    const double* src = U_.data() + NC * node(sidx);
    for (int c = 0; c < NC; ++c) u[NC * q + c] = src[c];
  }
  if (!seg.periodic) {
    for (int c = 0; c < NC; ++c) {
      u[NC * 1 + c] = 2.0 * u[NC * 2 + c] - u[NC * 3 + c];
      u[NC * 0 + c] = 2.0 * u[NC * 1 + c] - u[NC * 2 + c];
      u[NC * (m + 2) + c] = 2.0 * u[NC * (m + 1) + c] - u[NC * m + c];
      u[NC * (m + 3) + c] = 2.0 * u[NC * (m + 2) + c] - u[NC * (m + 1) + c];
    }
  }
  // Fluxes and spectral radii on nodes qa..qb.
  const int qa = seg.periodic ? 1 : 2, qb = seg.periodic ? m + 2 : m + 1;
  for (int q = 0; q < m + 4; ++q) {
    const double* uq = u + NC * q;
    p[q] = (gamma - 1.0) * (uq[kEnergy] - 0.5 * (uq[kMomX] * uq[kMomX] + uq[kMomY] * uq[kMomY] + uq[kMomZ] * uq[kMomZ]) / uq[kRho]);
  }
  for (int q = qa; q <= qb; ++q) {
    int sidx = seg.lo - 2 + q;
    if (seg.periodic) sidx = (sidx % nd + nd) % nd;
    const double* mq = metrics_.m.data() + kNumMetric * node(sidx);
    double pq;
    sig[q] = contravariant_flux(u + NC * q, mq, d, gamma, f + NC * q, pq);
    // JST pressure sensor nu = |p+ - 2p + p-| / (p+ + 2p + p-).
    nu[q] = std::abs(p[q + 1] - 2.0 * p[q] + p[q - 1]) / std::abs(p[q + 1] + 2.0 * p[q] + p[q - 1]);
  }
  // Dissipative fluxes at faces q+1/2 (q = fa..fb):
  //   d = s_f [eps2 (u_{q+1} - u_q) - eps4 (u_{q+2} - 3 u_{q+1} + 3 u_q - u_{q-1})],
  //   s_f = (sigma_q + sigma_{q+1}) / 2, eps2 = k2 max(nu_q, nu_{q+1}), eps4 = max(0, k4 - eps2).
  const int fa = qa, fb = qb - 1;
  for (int q = fa; q <= fb; ++q) {
    const double sf = 0.5 * (sig[q] + sig[q + 1]);
    const double e2 = k2 * std::max(nu[q], nu[q + 1]);
    const double e4 = std::max(0.0, k4 - e2);
    const double* um = u + NC * (q - 1);
    for (int c = 0; c < NC; ++c) {
      const double d1 = um[2 * NC + c] - um[NC + c];
      const double d3 = um[3 * NC + c] - 3.0 * um[2 * NC + c] + 3.0 * um[NC + c] - um[c];
      dis[NC * q + c] = sf * (e2 * d1 - e4 * d3);
    }
  }
  // R += (F_{q+1} - F_{q-1}) / 2 - (d_{q+1/2} - d_{q-1/2}) on the updated nodes.
  const int ra = seg.periodic ? 2 : 3, rb = seg.periodic ? m + 1 : m;
  for (int q = ra; q <= rb; ++q) {
    double* r = R_.data() + NC * node(seg.lo - 2 + q);
    for (int c = 0; c < NC; ++c)
      r[c] += 0.5 * (f[NC * (q + 1) + c] - f[NC * (q - 1) + c]) - (dis[NC * q + c] - dis[NC * (q - 1) + c]);
  }
}

double EulerSolver::scale_residual(double cfl, double dt_s) {
  const std::size_t np = grid_.points();
  const double* m = metrics_.m.data();
  const double phii = 1.0 / (1.0 + (cfl > 0.0 ? 0.0 : par_.phi));
  double sum = 0.0;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum, count)
  for (std::size_t p = 0; p < np; ++p) {
    double* r = R_.data() + NC * p;
    if (bc_[p]) {
      for (int c = 0; c < NC; ++c) r[c] = 0.0;
      hJ_[p] = 0.0;
      continue;
    }
    const double* mp = m + kNumMetric * p;
    const double J = 1.0 / mp[kJinv];
    sum += (J * r[kRho]) * (J * r[kRho]);
    ++count;
    double hj;
    if (cfl > 0.0) {
      const double* u = U_.data() + NC * p;
      hj = cfl / (spectral_radius(u, mp, 0, par_.gamma) + spectral_radius(u, mp, 1, par_.gamma) +
                  spectral_radius(u, mp, 2, par_.gamma));
    } else {
      hj = phii * dt_s * J;
    }
    hJ_[p] = hj;
    for (int c = 0; c < NC; ++c) r[c] *= -hj;
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

// ---------------------------------------------------------------------------------------------
// Implicit side: [I + h J delta_d (A_hat_d) - h J c D_d] per direction, diagonalised (Pulliam &
// Chaussee 1981): A_hat = T Lambda T^-1 at each node and delta(T Lambda T^-1 dU) ~ T delta(Lambda
// T^-1 dU). The eigenvalue xi_t + xi_hat.u is fourfold, so we use the spectral projectors instead of
// an explicit tangent basis: dU = P0 dU + c+ r+ + c- r-, with
//   r+- = [1, u +- a n, H +- a u_n],   c+- = (dp +- rho a n.du) / (2 a^2),
// n = xi_hat/|xi_hat|, (dp, du) the linearised primitive changes of dU. Every component of P0 dU
// shares the operator of the eigenvalue lambda0, c+- that of lambda0 +- a|xi_hat|: three scalar
// pentadiagonal systems per line (one with five right-hand sides), identical to the five of T^-1.

void EulerSolver::implicit_sweep(int d) {
  for_each_line_segment(d, [this, d](Scratch& s, std::size_t base, std::size_t stride, const Segment& seg) {
    sweep_line(s, d, base, stride, seg);
  });
}

void EulerSolver::sweep_line(Scratch& s, int d, std::size_t base, std::size_t stride, const Segment& seg) {
  const int m = seg.hi - seg.lo + 1;
  const double gamma = par_.gamma, gm1 = gamma - 1.0, k2 = par_.k2, k4 = par_.k4, ci = par_.implicit_dissipation;
  double* w = s.w.data();      // 7 per node: P0 dU (5), c+, c-
  double* rp = s.cp.data();    // r+ (5 per node)
  double* rm = s.cm.data();    // r- (5 per node)
  double* lam = s.lam.data();  // lambda0, lambda+, lambda- per node
  double* sig = s.sig.data();
  double* p = s.p.data();
  double* hj = s.hj.data();
  const std::size_t L = static_cast<std::size_t>(max_line_) + 4;
  double* band = s.band.data();  // 3 matrices x 5 bands (a,b,c,d,e), each L long; + 5 dissipation bands
  auto B = [&](int mat, int k) { return band + (static_cast<std::size_t>(5 * mat + k)) * L; };
  bool any = false;
  for (int q = 0; q < m; ++q) {
    const std::size_t nq = base + stride * static_cast<std::size_t>(seg.lo + q);
    const double* u = U_.data() + NC * nq;
    const double* mq = metrics_.m.data() + kNumMetric * nq;
    const double* r = R_.data() + NC * nq;
    const double rho = u[kRho], ir = 1.0 / rho;
    const double vx = u[kMomX] * ir, vy = u[kMomY] * ir, vz = u[kMomZ] * ir, q2 = vx * vx + vy * vy + vz * vz;
    const double pr = gm1 * (u[kEnergy] - 0.5 * rho * q2);
    p[q] = pr;
    const double a = std::sqrt(gamma * std::abs(pr) * ir);
    const double mx = mq[3 * d], my = mq[3 * d + 1], mz = mq[3 * d + 2];
    const double mag = std::sqrt(mx * mx + my * my + mz * mz), im = 1.0 / mag;
    const double nx = mx * im, ny = my * im, nz = mz * im;
    const double un = nx * vx + ny * vy + nz * vz;
    const double l0 = mq[kXiT + d] + mx * vx + my * vy + mz * vz;
    lam[3 * q] = l0;
    lam[3 * q + 1] = l0 + a * mag;
    lam[3 * q + 2] = l0 - a * mag;
    sig[q] = std::abs(l0) + a * mag;
    const double H = (u[kEnergy] + pr) * ir;
    double* up = rp + NC * q;
    double* um = rm + NC * q;
    up[0] = 1.0; up[1] = vx + a * nx; up[2] = vy + a * ny; up[3] = vz + a * nz; up[4] = H + a * un;
    um[0] = 1.0; um[1] = vx - a * nx; um[2] = vy - a * ny; um[3] = vz - a * nz; um[4] = H - a * un;
    const bool bcn = bc_[nq] != 0 || (!seg.periodic && (q == 0 || q == m - 1));
    hj[q] = bcn ? -1.0 : hJ_[nq];
    double* wq = w + 7 * q;
    if (bcn) {
      for (int c = 0; c < 7; ++c) wq[c] = 0.0;
      continue;
    }
    any = true;
    // Linearised primitive changes of dU = r.
    const double dr = r[kRho];
    const double dux = (r[kMomX] - vx * dr) * ir, duy = (r[kMomY] - vy * dr) * ir, duz = (r[kMomZ] - vz * dr) * ir;
    const double dp = gm1 * (r[kEnergy] - (vx * r[kMomX] + vy * r[kMomY] + vz * r[kMomZ]) + 0.5 * q2 * dr);
    const double dun = nx * dux + ny * duy + nz * duz;
    const double i2a2 = 0.5 / (a * a);
    const double cplus = (dp + rho * a * dun) * i2a2, cminus = (dp - rho * a * dun) * i2a2;
    for (int c = 0; c < NC; ++c) wq[c] = r[c] - cplus * up[c] - cminus * um[c];
    wq[5] = cplus;
    wq[6] = cminus;
  }
  if (!any) {
    for (int q = 0; q < m; ++q) {
      double* r = R_.data() + NC * (base + stride * static_cast<std::size_t>(seg.lo + q));
      for (int c = 0; c < NC; ++c) r[c] = 0.0;
    }
    return;
  }
  // Dissipation bands (linearisation of -D with frozen coefficients, times the implicit factor).
  double* da = B(3, 0); double* db = B(3, 1); double* dc = B(3, 2); double* dd = B(3, 3); double* de = B(3, 4);
  for (int q = 0; q < m; ++q) { da[q] = db[q] = dc[q] = dd[q] = de[q] = 0.0; }
  auto nu_at = [&](int q) {
    if (q <= 0 || q >= m - 1) return 0.0;
    return std::abs(p[q + 1] - 2.0 * p[q] + p[q - 1]) / std::abs(p[q + 1] + 2.0 * p[q] + p[q - 1]);
  };
  double nu_prev = nu_at(0);
  for (int q = 0; q + 1 < m; ++q) {  // face q+1/2
    const double nu_next = nu_at(q + 1);
    const double sf = 0.5 * (sig[q] + sig[q + 1]);
    const double e2 = sf * k2 * std::max(nu_prev, nu_next) ;
    const double e4 = sf * std::max(0.0, k4 - k2 * std::max(nu_prev, nu_next));
    nu_prev = nu_next;
    // Row q (face is its "+" face) and row q+1 (face is its "-" face).
    // row q:   col q+2: e4, col q+1: -e2 - 3e4, col q: e2 + 3e4, col q-1: -e4
    dc[q] += e2 + 3.0 * e4; dd[q] += -e2 - 3.0 * e4; de[q] += e4; db[q] += -e4;
    // row q+1: col q+2: -e4, col q+1: e2 + 3e4, col q: -e2 - 3e4, col q-1: e4
    const int r1 = q + 1;
    dd[r1] += -e4; dc[r1] += e2 + 3.0 * e4; db[r1] += -e2 - 3.0 * e4; da[r1] += e4;
  }
  for (int mat = 0; mat < 3; ++mat) {
    double* A = B(mat, 0); double* Bb = B(mat, 1); double* C = B(mat, 2); double* D = B(mat, 3); double* E = B(mat, 4);
    for (int q = 0; q < m; ++q) {
      if (hj[q] < 0.0) {  // boundary-condition node: identity row, Delta = 0
        A[q] = Bb[q] = D[q] = E[q] = 0.0;
        C[q] = 1.0;
        continue;
      }
      const double h = hj[q], hc = h * ci;
      A[q] = q >= 2 ? hc * da[q] : 0.0;
      Bb[q] = q >= 1 ? hc * db[q] - 0.5 * h * lam[3 * (q - 1) + mat] : 0.0;
      C[q] = 1.0 + hc * dc[q];
      D[q] = q + 1 < m ? hc * dd[q] + 0.5 * h * lam[3 * (q + 1) + mat] : 0.0;
      E[q] = q + 2 < m ? hc * de[q] : 0.0;
    }
  }
  solve_pentadiagonal(m, B(0, 0), B(0, 1), B(0, 2), B(0, 3), B(0, 4), w, 5, 7);
  solve_pentadiagonal(m, B(1, 0), B(1, 1), B(1, 2), B(1, 3), B(1, 4), w + 5, 1, 7);
  solve_pentadiagonal(m, B(2, 0), B(2, 1), B(2, 2), B(2, 3), B(2, 4), w + 6, 1, 7);
  for (int q = 0; q < m; ++q) {
    double* r = R_.data() + NC * (base + stride * static_cast<std::size_t>(seg.lo + q));
    const double* wq = w + 7 * q;
    const double* up = rp + NC * q;
    const double* um = rm + NC * q;
    for (int c = 0; c < NC; ++c) r[c] = wq[c] + wq[5] * up[c] + wq[6] * um[c];
  }
}

void EulerSolver::update() {
  const std::size_t np = grid_.points();
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < np; ++p) {
    if (bc_[p]) continue;
    for (int c = 0; c < NC; ++c) U_[NC * p + static_cast<std::size_t>(c)] += R_[NC * p + static_cast<std::size_t>(c)];
  }
}

void EulerSolver::check_positivity() const {
  const std::size_t np = grid_.points();
  std::size_t bad = np;
#pragma omp parallel for schedule(static) reduction(min : bad)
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

double EulerSolver::steady_iteration(double cfl) {
  const double saved_phi = par_.phi;
  par_.phi = 0.0;
  compute_residual(0.0);
  const double res = scale_residual(cfl, 0.0);
  for (int d = 0; d < 3; ++d) implicit_sweep(d);
  update();
  apply_boundary_conditions();
  par_.phi = saved_phi;
  check_positivity();
  return res;
}

double EulerSolver::subiteration(double dt, double dt_s) {
  const double saved_phi = par_.phi;
  if (!have_previous_level_) par_.phi = 0.0;
  compute_residual(dt);
  const double res = scale_residual(0.0, dt_s);
  par_.phi = saved_phi;
  for (int d = 0; d < 3; ++d) implicit_sweep(d);
  update();
  apply_boundary_conditions();
  check_positivity();
  return res;
}

}  // namespace aero::fluid
