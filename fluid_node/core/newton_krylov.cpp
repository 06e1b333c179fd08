#include "fluid_node/core/newton_krylov.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "fluid_node/core/conserved.hpp"
#include "fluid_node/core/euler_solver.hpp"

namespace aero::fluid {

namespace {

constexpr int NC = kNumCons;
/// b of the Knoll & Keyes (2004, section 2.2) perturbation: about sqrt(double round-off).
constexpr double kPerturbation = 1e-6;

/// Calls f(i0, i1) on the same contiguous range of [0, n) per thread as every other call with
/// the same thread count (elementwise operations; the reductions use the same partition).
template <class F>
void for_range(std::size_t n, F&& f) {
#pragma omp parallel
  {
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads()), t = static_cast<std::size_t>(omp_get_thread_num());
    f(n * t / nt, n * (t + 1) / nt);
  }
}

}  // namespace

std::size_t NewtonKrylov::bytes_allocated() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t s = b(u0_) + b(r0_) + b(x_) + b(h_) + b(hr_) + b(cs_) + b(sn_) + b(g_) + b(y_) + b(partial_);
  for (const auto& v : v_) s += b(v);
  for (const auto& z : z_) s += b(z);
  return s;
}

void NewtonKrylov::ensure(std::size_t n, int m) {
  const std::size_t nt = static_cast<std::size_t>(omp_get_max_threads());
  if (partial_.size() < nt) partial_.assign(nt, 0.0);
  if (u0_.size() == n && m_ == m) return;
  m_ = m;
  const std::size_t mm = static_cast<std::size_t>(m);
  u0_.assign(n, 0.0);
  r0_.assign(n, 0.0);
  x_.assign(n, 0.0);
  v_.assign(mm + 1, std::vector<double>(n, 0.0));
  z_.assign(mm, std::vector<double>(n, 0.0));
  h_.assign((mm + 1) * mm, 0.0);
  hr_.assign((mm + 1) * mm, 0.0);
  cs_.assign(mm, 0.0);
  sn_.assign(mm, 0.0);
  g_.assign(mm + 1, 0.0);
  y_.assign(mm, 0.0);
}

double NewtonKrylov::dot(const std::vector<double>& a, const std::vector<double>& b) {
  std::fill(partial_.begin(), partial_.end(), 0.0);
  const double* pa = a.data();
  const double* pb = b.data();
  double* part = partial_.data();
  for_range(a.size(), [&](std::size_t i0, std::size_t i1) {
    double s = 0.0;
    for (std::size_t i = i0; i < i1; ++i) s += pa[i] * pb[i];
    part[omp_get_thread_num()] = s;
  });
  double s = 0.0;
  for (double p : partial_) s += p;  // in thread order: the same sum for the same thread count
  return s;
}

void NewtonKrylov::jacobian_product(EulerSolver& s, double dt, double phi, const std::vector<double>& z,
                                    std::vector<double>& w) {
  const double nz = std::sqrt(dot(z, z));
  if (!(nz > 0.0)) {
    std::fill(w.begin(), w.end(), 0.0);
    return;
  }
  const double eps = kPerturbation * (1.0 + mean_abs_u_) / nz;
  double* u = s.state().data();
  const double* u0 = u0_.data();
  const double* pz = z.data();
  for_range(u0_.size(), [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) u[i] = u0[i] + eps * pz[i];
  });
  // The boundary nodes follow the perturbed interior (z is zero on them), so the product is the
  // derivative of R(BC(U)) along z.
  s.apply_boundary_conditions();
  s.compute_residual(dt, phi);
  ++stats_.residual_evaluations;
  const double* r = s.residual().data();
  const double* r0 = r0_.data();
  const double* hj = s.row_scale().data();
  const unsigned char* bc = s.bc_mask().data();
  double* pw = w.data();
  const double ie = 1.0 / eps;
  for_range(u0_.size() / NC, [&](std::size_t p0, std::size_t p1) {
    for (std::size_t p = p0; p < p1; ++p) {
      const double d = bc[p] ? 0.0 : hj[p] * ie;
      for (std::size_t i = NC * p; i < NC * p + NC; ++i) {
        pw[i] = bc[p] ? 0.0 : d * (r[i] - r0[i]);
        u[i] = u0[i];
      }
    }
  });
}

void NewtonKrylov::precondition(EulerSolver& s, double dtau, double phi, std::vector<double>& v, double scale,
                                std::vector<double>& out) {
  // v *= scale (normalising the Arnoldi vector in the same pass), then implicit_side on
  // r = -v / (h J): it forms -h J r = v and applies L^-1. The row scale it recomputes is that of
  // U0 (U is U0 between the residual evaluations), the same as D. The result is swapped into
  // `out` (no copy; the solver's residual array takes out's old storage).
  std::vector<double>& r = s.mutable_residual();
  const double* hj = s.row_scale().data();
  double* pv = v.data();
  double* pr = r.data();
  for_range(v.size() / NC, [&](std::size_t p0, std::size_t p1) {
    for (std::size_t p = p0; p < p1; ++p) {
      const double f = hj[p] > 0.0 ? -1.0 / hj[p] : 0.0;
      for (std::size_t i = NC * p; i < NC * p + NC; ++i) {
        pv[i] *= scale;
        pr[i] = f * pv[i];
      }
    }
  });
  s.implicit_side(0.0, dtau, phi);
  ++stats_.preconditioner_applications;
  out.swap(r);
}

double NewtonKrylov::cycle(EulerSolver& s, double dt, double dtau, double phi, double beta, double target) {
  // Right-preconditioned GMRES (Saad & Schultz 1986, Algorithm 4 with M^-1 applied on the right):
  // Arnoldi with modified Gram-Schmidt on A M^-1, A = D J_R; the least-squares problem
  // min || beta e1 - H y || by Givens rotations, whose last entry is the residual norm.
  const std::size_t mp = static_cast<std::size_t>(m_) + 1;
  auto H = [&](std::vector<double>& a, int i, int j) -> double& { return a[static_cast<std::size_t>(i) + mp * static_cast<std::size_t>(j)]; };
  std::fill(g_.begin(), g_.end(), 0.0);
  g_[0] = beta;
  double rho = beta;
  int k = 0;
  for (int j = 0; j < m_; ++j) {
    std::vector<double>& w = v_[static_cast<std::size_t>(j) + 1];
    jacobian_product(s, dt, phi, z_[static_cast<std::size_t>(j)], w);
    ++stats_.krylov_vectors;
    // Modified Gram-Schmidt with the subtraction of v_{i-1} and the product with v_i in one pass
    // (the same operations in the same order as the textbook loop); the last pass gives |w|^2.
    double hn = 0.0;
    for (int i = 0; i <= j + 1; ++i) {
      const double* prev = i > 0 ? v_[static_cast<std::size_t>(i) - 1].data() : nullptr;
      const double* cur = i <= j ? v_[static_cast<std::size_t>(i)].data() : w.data();
      const double hp = i > 0 ? H(h_, i - 1, j) : 0.0;
      double* pw = w.data();
      std::fill(partial_.begin(), partial_.end(), 0.0);
      double* part = partial_.data();
      for_range(w.size(), [&](std::size_t i0, std::size_t i1) {
        double sum = 0.0;
        if (prev) {
          for (std::size_t q = i0; q < i1; ++q) {
            pw[q] -= hp * prev[q];
            sum += pw[q] * cur[q];
          }
        } else {
          for (std::size_t q = i0; q < i1; ++q) sum += pw[q] * cur[q];
        }
        part[omp_get_thread_num()] = sum;
      });
      double sum = 0.0;
      for (double p : partial_) sum += p;
      if (i <= j)
        H(h_, i, j) = sum;
      else
        hn = std::sqrt(sum);
    }
    H(h_, j + 1, j) = hn;
    for (int i = 0; i <= j + 1; ++i) H(hr_, i, j) = H(h_, i, j);
    for (int i = 0; i < j; ++i) {
      const double a = H(hr_, i, j), b = H(hr_, i + 1, j);
      H(hr_, i, j) = cs_[static_cast<std::size_t>(i)] * a + sn_[static_cast<std::size_t>(i)] * b;
      H(hr_, i + 1, j) = -sn_[static_cast<std::size_t>(i)] * a + cs_[static_cast<std::size_t>(i)] * b;
    }
    const double a = H(hr_, j, j), b = H(hr_, j + 1, j), r = std::hypot(a, b);
    const std::size_t uj = static_cast<std::size_t>(j);
    cs_[uj] = r > 0.0 ? a / r : 1.0;
    sn_[uj] = r > 0.0 ? b / r : 0.0;
    H(hr_, j, j) = r;
    H(hr_, j + 1, j) = 0.0;
    g_[uj + 1] = -sn_[uj] * g_[uj];
    g_[uj] = cs_[uj] * g_[uj];
    rho = std::abs(g_[uj + 1]);
    k = j + 1;
    if (rho <= target || !(hn > 0.0) || k == m_) break;
    precondition(s, dtau, phi, w, 1.0 / hn, z_[uj + 1]);
  }
  // y = R_k^-1 g (back substitution), x += Z y.
  for (int i = k - 1; i >= 0; --i) {
    double t = g_[static_cast<std::size_t>(i)];
    for (int l = i + 1; l < k; ++l) t -= H(hr_, i, l) * y_[static_cast<std::size_t>(l)];
    const double d = H(hr_, i, i);
    y_[static_cast<std::size_t>(i)] = d != 0.0 ? t / d : 0.0;
  }
  k_ = k;
  double* px = x_.data();
  for_range(x_.size(), [&](std::size_t i0, std::size_t i1) {
    for (int l = 0; l < k; ++l) {
      const double yl = y_[static_cast<std::size_t>(l)];
      const double* pz = z_[static_cast<std::size_t>(l)].data();
      for (std::size_t q = i0; q < i1; ++q) px[q] += yl * pz[q];
    }
  });
  return rho;
}

double NewtonKrylov::subiteration(EulerSolver& s, double dt, double dtau, double phi) {
  const SchemeParameters& par = s.parameters();
  const std::size_t n = s.state().size();
  ensure(n, std::max(1, par.krylov_dimension));
  stats_ = {};
  // Base state U0 (boundary nodes consistent with the interior), R0 = R(U0).
  s.apply_boundary_conditions();
  s.compute_residual(dt, phi);
  ++stats_.residual_evaluations;
  {
    const double* u = s.state().data();
    const double* r = s.residual().data();
    double* u0 = u0_.data();
    double* r0 = r0_.data();
    double* px = x_.data();
    std::fill(partial_.begin(), partial_.end(), 0.0);
    double* part = partial_.data();
    for_range(n, [&](std::size_t i0, std::size_t i1) {
      double a = 0.0;
      for (std::size_t i = i0; i < i1; ++i) {
        u0[i] = u[i];
        r0[i] = r[i];
        px[i] = 0.0;
        a += std::abs(u[i]);
      }
      part[omp_get_thread_num()] = a;
    });
    double a = 0.0;
    for (double p : partial_) a += p;
    mean_abs_u_ = a / static_cast<double>(n);
  }
  // The factored update L^-1 (-D R0) = M^-1 b: with b = -D R0 = beta v_0 it is beta z_0.
  const double res = s.implicit_side(0.0, dtau, phi);
  ++stats_.preconditioner_applications;
  {
    const double* hj = s.row_scale().data();
    const unsigned char* bc = s.bc_mask().data();
    const double* r0 = r0_.data();
    double* b = v_[0].data();
    for_range(n / NC, [&](std::size_t p0, std::size_t p1) {
      for (std::size_t p = p0; p < p1; ++p)
        for (std::size_t i = NC * p; i < NC * p + NC; ++i) b[i] = bc[p] ? 0.0 : -hj[p] * r0[i];
    });
  }
  const double beta = std::sqrt(dot(v_[0], v_[0]));
  stats_.scaled_residual_norm = beta;
  double rho = beta;
  if (beta > 0.0) {
    const double ib = 1.0 / beta;
    {
      double* v0 = v_[0].data();
      double* z0 = z_[0].data();
      const double* r = s.residual().data();
      for_range(n, [&](std::size_t i0, std::size_t i1) {
        for (std::size_t i = i0; i < i1; ++i) {
          v0[i] *= ib;
          z0[i] = r[i] * ib;
        }
      });
    }
    const double target = par.krylov_forcing * beta;
    const int cycles = std::max(1, par.krylov_cycles);
    for (int c = 0; c < cycles; ++c) {
      const double cycle_beta = rho;
      rho = cycle(s, dt, dtau, phi, cycle_beta, target);
      ++stats_.cycles;
      if (rho <= target || c + 1 == cycles || k_ == 0 || !(rho > 0.0)) break;
      // Restart (GMRES(m), Saad & Schultz 1986): by the Arnoldi relation A M^-1 V_k = V_{k+1} H
      // the cycle's linear residual is V_{k+1} (beta e1 - H y); no extra Jacobian product.
      const std::size_t mp = static_cast<std::size_t>(m_) + 1;
      for (int i = 0; i <= k_; ++i) {
        double t = i == 0 ? cycle_beta : 0.0;
        for (int l = std::max(0, i - 1); l < k_; ++l)
          t -= h_[static_cast<std::size_t>(i) + mp * static_cast<std::size_t>(l)] * y_[static_cast<std::size_t>(l)];
        g_[static_cast<std::size_t>(i)] = t;
      }
      std::vector<double>& r = z_[0];  // free until the preconditioner refills it
      double* pr = r.data();
      for_range(n, [&](std::size_t i0, std::size_t i1) {
        std::fill(pr + i0, pr + i1, 0.0);
        for (int l = 0; l <= k_; ++l) {
          const double gl = g_[static_cast<std::size_t>(l)];
          const double* pv = v_[static_cast<std::size_t>(l)].data();
          for (std::size_t q = i0; q < i1; ++q) pr[q] += gl * pv[q];
        }
      });
      rho = std::sqrt(dot(r, r));
      if (!(rho > 0.0)) break;
      v_[0].swap(r);
      precondition(s, dtau, phi, v_[0], 1.0 / rho, z_[0]);
    }
  }
  stats_.linear_relative_residual = beta > 0.0 ? rho / beta : 0.0;
  s.mutable_residual().swap(x_);  // Delta U where update() takes it (x_ is cleared at the next call)
  s.update(true);
  s.apply_boundary_conditions();
  s.check_positivity();
  return res;
}

}  // namespace aero::fluid
