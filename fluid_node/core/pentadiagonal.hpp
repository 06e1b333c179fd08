#pragma once
// Scalar pentadiagonal solve by Gaussian elimination without pivoting (the implicit operators of
// the diagonalised Beam-Warming scheme are diagonally dominant). Row q:
//   a[q] x[q-2] + b[q] x[q-1] + c[q] x[q] + d[q] x[q+1] + e[q] x[q+2] = r[q]
// with `nrhs` right-hand sides stored r[q * rstride + s], s < nrhs. Bands are overwritten.
namespace aero::fluid {

inline void solve_pentadiagonal(int m, double* a, double* b, double* c, double* d, double* e, double* r, int nrhs,
                                int rstride) {
  for (int q = 0; q < m; ++q) {
    double* rq = r + q * rstride;
    if (q >= 2) {
      const double f = a[q];
      const double* r2 = rq - 2 * rstride;
      b[q] -= f * d[q - 2];
      c[q] -= f * e[q - 2];
      for (int s = 0; s < nrhs; ++s) rq[s] -= f * r2[s];
    }
    if (q >= 1) {
      const double f = b[q];
      const double* r1 = rq - rstride;
      c[q] -= f * d[q - 1];
      d[q] -= f * e[q - 1];
      for (int s = 0; s < nrhs; ++s) rq[s] -= f * r1[s];
    }
    const double inv = 1.0 / c[q];
    d[q] *= inv;
    e[q] *= inv;
    for (int s = 0; s < nrhs; ++s) rq[s] *= inv;
  }
  for (int q = m - 2; q >= 0; --q) {
    double* rq = r + q * rstride;
    for (int s = 0; s < nrhs; ++s) {
      rq[s] -= d[q] * rq[rstride + s];
      if (q + 2 < m) rq[s] -= e[q] * rq[2 * rstride + s];
    }
  }
}

}  // namespace aero::fluid
