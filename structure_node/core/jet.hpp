#pragma once
// Forward automatic differentiation over a fixed number N of variables: a "jet" carries a value,
// its gradient and, when kHessian (the default), its (symmetric) Hessian, so that one evaluation
// of a smooth kinematic map gives the map, its Jacobian and its second derivatives exactly (to
// round-off). Used for the co-rotational element kinematics (corotational_element.hpp), where the
// second derivatives of the deformational displacements are the stress-stiffening (geometric)
// terms of the consistent tangent; the internal force alone needs first derivatives only
// (Jet<N, false>: no Hessian is stored or computed). Fixed-size Eigen storage: no allocation.
#include <cmath>

#include <Eigen/Core>

namespace aero::structure {

namespace jet_detail {
struct NoHessian {};
template <int N, bool kHessian>
struct Hessian {
  using type = Eigen::Matrix<double, N, N>;
  static type zero() { return type::Zero(); }
};
template <int N>
struct Hessian<N, false> {
  using type = NoHessian;
  static type zero() { return {}; }
};
}  // namespace jet_detail

template <int N, bool kHessian = true>
struct Jet {
  using Grad = Eigen::Matrix<double, N, 1>;
  using Hess = typename jet_detail::Hessian<N, kHessian>::type;
  double v = 0.0;
  Grad g = Grad::Zero();
  [[no_unique_address]] Hess H = jet_detail::Hessian<N, kHessian>::zero();

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT: constants promote implicitly
  /// The independent variable number i with value `value`.
  static Jet variable(double value, int i) {
    Jet j(value);
    j.g(i) = 1.0;
    return j;
  }
  /// Uninitialised gradient and Hessian (for the operators below, which write every entry).
  struct Uninitialised {};
  explicit Jet(Uninitialised) : g(), H() {}
};

// The operators write each entry once in plain loops over the fixed size (no zero-filling of
// temporaries, no out-of-line outer products): the co-rotational element's cost is mostly here.
template <int N, bool K>
Jet<N, K> operator+(const Jet<N, K>& a, const Jet<N, K>& b) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  if constexpr (K) r.H = a.H + b.H;
  return r;
}
template <int N, bool K>
Jet<N, K> operator-(const Jet<N, K>& a, const Jet<N, K>& b) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  if constexpr (K) r.H = a.H - b.H;
  return r;
}
template <int N, bool K>
Jet<N, K> operator-(const Jet<N, K>& a) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = -a.v;
  r.g = -a.g;
  if constexpr (K) r.H = -a.H;
  return r;
}
template <int N, bool K>
Jet<N, K> operator*(double s, const Jet<N, K>& a) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = s * a.v;
  r.g = s * a.g;
  if constexpr (K) r.H = s * a.H;
  return r;
}
template <int N, bool K>
Jet<N, K> operator*(const Jet<N, K>& a, double s) { return s * a; }
/// Product rule to second order: (ab)'' = a b'' + b a'' + a' b'^T + b' a'^T.
template <int N, bool K>
Jet<N, K> operator*(const Jet<N, K>& a, const Jet<N, K>& b) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = a.v * b.v;
  for (int i = 0; i < N; ++i) r.g(i) = a.v * b.g(i) + b.v * a.g(i);
  if constexpr (K)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
        r.H(i, j) = a.v * b.H(i, j) + b.v * a.H(i, j) + a.g(i) * b.g(j) + b.g(i) * a.g(j);
  return r;
}
template <int N, bool K>
Jet<N, K>& operator+=(Jet<N, K>& a, const Jet<N, K>& b) {
  a.v += b.v;
  a.g += b.g;
  if constexpr (K) a.H += b.H;
  return a;
}

/// Chain rule of a scalar function f with f(a.v) = f0, f'(a.v) = f1, f''(a.v) = f2.
template <int N, bool K>
Jet<N, K> chain(const Jet<N, K>& a, double f0, double f1, double f2) {
  Jet<N, K> r{typename Jet<N, K>::Uninitialised{}};
  r.v = f0;
  for (int i = 0; i < N; ++i) r.g(i) = f1 * a.g(i);
  if constexpr (K)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) r.H(i, j) = f1 * a.H(i, j) + f2 * a.g(i) * a.g(j);
  return r;
}

/// 1 / sqrt(x), x > 0.
template <int N, bool K>
Jet<N, K> rsqrt(const Jet<N, K>& a) {
  const double s = 1.0 / std::sqrt(a.v);
  return chain(a, s, -0.5 * s * s * s, 0.75 * s * s * s * s * s);
}

// Plain doubles take the same code path as jets in the templated kinematics.
inline double rsqrt(double x) { return 1.0 / std::sqrt(x); }
inline double value_of(double x) { return x; }
template <int N, bool K>
double value_of(const Jet<N, K>& a) { return a.v; }

/// Lifts a jet over N variables into one over M >= N variables: variable i of `a` becomes
/// variable map[i] of the result.
template <int M, int N>
Jet<M> lift(const Jet<N>& a, const int (&map)[N]) {
  Jet<M> r(a.v);
  for (int i = 0; i < N; ++i) {
    r.g(map[i]) = a.g(i);
    for (int j = 0; j < N; ++j) r.H(map[i], map[j]) = a.H(i, j);
  }
  return r;
}

}  // namespace aero::structure
