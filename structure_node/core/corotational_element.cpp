#include "structure_node/core/corotational_element.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

#include "structure_node/core/jet.hpp"

namespace aero::structure {

namespace {

template <class S>
using V3 = std::array<S, 3>;

template <class S>
V3<S> operator-(const V3<S>& a, const V3<S>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
template <class S>
V3<S> operator+(const V3<S>& a, const V3<S>& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
template <class S, class T>
V3<S> scaled(const T& s, const V3<S>& a) { return {s * a[0], s * a[1], s * a[2]}; }
template <class S>
S dot(const V3<S>& a, const V3<S>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// The best-fit element frame of element_frame.hpp (rows e1, e2, e3 of R_c) and the centroid,
/// on node positions of any scalar type.
template <class S>
void corotated_frame(const std::array<V3<S>, 4>& x, std::array<V3<S>, 3>& e, V3<S>& c) {
  c = scaled(0.25, x[0] + x[1] + x[2] + x[3]);
  const V3<S> n = cross(x[2] - x[0], x[3] - x[1]);
  e[2] = scaled(rsqrt(dot(n, n)), n);
  V3<S> a = scaled(0.5, (x[1] - x[0]) + (x[2] - x[3]));
  a = a - scaled(dot(a, e[2]), e[2]);
  e[0] = scaled(rsqrt(dot(a, a)), a);
  e[1] = cross(e[2], e[0]);
}

/// g(x) = asin(sqrt(x)) / sqrt(x) and its first two derivatives: the factor theta / sin(theta)
/// of the rotation log as a function of x = sin^2(theta) (theta in [0, 90 deg)).
void asin_ratio(double x, double& g0, double& g1, double& g2) {
  if (x < 1e-3) {  // Taylor series of asin(r)/r in x = r^2 (error below 1e-16 here)
    g0 = 1.0 + x * (1.0 / 6.0 + x * (3.0 / 40.0 + x * (5.0 / 112.0 + x * (35.0 / 1152.0 + x * 63.0 / 2816.0))));
    g1 = 1.0 / 6.0 + x * (3.0 / 20.0 + x * (15.0 / 112.0 + x * (35.0 / 288.0 + x * 315.0 / 2816.0)));
    g2 = 3.0 / 20.0 + x * (15.0 / 56.0 + x * (105.0 / 288.0 + x * 945.0 / 2112.0));
    return;
  }
  const double r = std::sqrt(x), q = 1.0 / std::sqrt(1.0 - x);
  g0 = std::asin(r) / r;
  // g' = (1/(2x)) (1/sqrt(1-x) - g);  g'' = -g'/x + (1/(2x)) (q^3/2 - g').
  g1 = 0.5 / x * (q - g0);
  g2 = -g1 / x + 0.5 / x * (0.5 * q * q * q - g1);
}

/// Rotation vector of the (near-identity, angle < 90 deg) rotation Q: theta = g(|v|^2) v with v
/// the axial vector of the skew part of Q.
template <int N, bool K>
V3<Jet<N, K>> rotation_log_jet(const std::array<V3<Jet<N, K>>, 3>& Q) {
  const V3<Jet<N, K>> v = {0.5 * (Q[2][1] - Q[1][2]), 0.5 * (Q[0][2] - Q[2][0]), 0.5 * (Q[1][0] - Q[0][1])};
  const double trace = Q[0][0].v + Q[1][1].v + Q[2][2].v;
  if (!(0.5 * (trace - 1.0) > 0.0))
    throw std::runtime_error(
        "co-rotational element: a deformational rotation exceeds 90 degrees (refine the mesh or reduce the load step)");
  const Jet<N, K> s2 = dot(v, v);
  double g0, g1, g2;
  asin_ratio(s2.v, g0, g1, g2);
  const Jet<N, K> g = chain(s2, g0, g1, g2);
  return {g * v[0], g * v[1], g * v[2]};
}

// Global element DOF of the translation variable 3a + k (a node, k component).
constexpr int translation_dof(int j) { return 6 * (j / 3) + j % 3; }

struct Kinematics {
  Vec24 d;      // deformational displacements, element frame
  Mat24 B;      // dd/dq
  Mat24 K_geo;  // sum_i lambda_i d^2 d_i / dq^2 (when lambda is given)
};

// Evaluates d and B and, with kSecond, the stress-stiffening matrix sum_i f_l,i d^2 d_i / dq^2
// (f_l = K_local d, contracted stage by stage once d is known).
template <bool kSecond>
void jet_kinematics(const ElementFrame& frame0, const CorotationalNodes& nodes, const Mat24* K_local, Vec24& d, Mat24& B,
                    Mat24* K_geo) {
  using J12 = Jet<12>;
  using J15 = Jet<15>;
  std::array<V3<J12>, 4> x;
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k) x[a][k] = J12::variable(nodes.x(a, k), 3 * a + k);
  std::array<V3<J12>, 3> e;
  V3<J12> c;
  corotated_frame(x, e, c);

  B.setZero();
  // Translational deformational displacements u_d,a,i = e_i . (x_a - c) - X0_a,i.
  std::array<J12, 12> du;
  for (int a = 0; a < 4; ++a) {
    const V3<J12> r = x[a] - c;
    const double X0[3] = {frame0.xy(a, 0), frame0.xy(a, 1), frame0.warp_m(a)};
    for (int i = 0; i < 3; ++i) {
      du[3 * a + i] = dot(e[i], r);
      d(6 * a + i) = du[3 * a + i].v - X0[i];
      for (int j = 0; j < 12; ++j) B(6 * a + i, translation_dof(j)) = du[3 * a + i].g(j);
    }
  }
  // Rotational: theta_d,a = log(R_c exp([phi]x) R_a R_0^T) at phi = 0, phi the variables 12..14.
  static constexpr int kIdentity12[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  std::array<V3<J15>, 3> e15;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) e15[i][k] = lift<15>(e[i][k], kIdentity12);
  std::array<V3<J15>, 4> dth;
  for (int a = 0; a < 4; ++a) {
    // E = I + [phi]x + [phi]x^2 / 2 (exact to second order at phi = 0).
    std::array<V3<J15>, 3> E;
    const J15 p[3] = {J15::variable(0.0, 12), J15::variable(0.0, 13), J15::variable(0.0, 14)};
    const V3<J15> S[3] = {{J15(0.0), -p[2], p[1]}, {p[2], J15(0.0), -p[0]}, {-p[1], p[0], J15(0.0)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        J15 s2 = S[i][0] * S[0][j] + S[i][1] * S[1][j] + S[i][2] * S[2][j];
        E[i][j] = S[i][j] + 0.5 * s2;
        if (i == j) E[i][j].v += 1.0;
      }
    // P = R_c E (rows of R_c are e_i), Q = P C with C = R_a R_0^T constant.
    const Eigen::Matrix3d C = nodes.R[a] * frame0.R.transpose();
    std::array<V3<J15>, 3> P, Q;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P[i][j] = e15[i][0] * E[0][j] + e15[i][1] * E[1][j] + e15[i][2] * E[2][j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Q[i][j] = C(0, j) * P[i][0] + C(1, j) * P[i][1] + C(2, j) * P[i][2];
    dth[a] = rotation_log_jet(Q);
    for (int i = 0; i < 3; ++i) {
      d(6 * a + 3 + i) = dth[a][i].v;
      for (int j = 0; j < 12; ++j) B(6 * a + 3 + i, translation_dof(j)) = dth[a][i].g(j);
      for (int k = 0; k < 3; ++k) B(6 * a + 3 + i, 6 * a + 3 + k) = dth[a][i].g(12 + k);
    }
  }
  if constexpr (kSecond) {
    const Vec24 lambda = (*K_local) * d;  // f_l
    K_geo->setZero();
    Eigen::Matrix<double, 12, 12> Ht = Eigen::Matrix<double, 12, 12>::Zero();
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 3; ++i) Ht.noalias() += lambda(6 * a + i) * du[3 * a + i].H;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) (*K_geo)(translation_dof(i), translation_dof(j)) += Ht(i, j);
    for (int a = 0; a < 4; ++a) {
      Eigen::Matrix<double, 15, 15> Hr = lambda(6 * a + 3) * dth[a][0].H;
      Hr.noalias() += lambda(6 * a + 4) * dth[a][1].H;
      Hr.noalias() += lambda(6 * a + 5) * dth[a][2].H;
      int dof[15];
      for (int j = 0; j < 12; ++j) dof[j] = translation_dof(j);
      for (int k = 0; k < 3; ++k) dof[12 + k] = 6 * a + 3 + k;
      for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) (*K_geo)(dof[i], dof[j]) += Hr(i, j);
    }
  }
}

// The fast path: the same d, B and sum_i f_l,i d^2 d_i / dq^2, by the chain rule through the
// low-dimensional pieces the kinematics actually depends on (exact to round-off, like the jets):
//  - the frame spin psi: R_c(x) = Rb exp(-[psi(x)]x) (Rb the current frame, psi(x_current) = 0;
//    Felippa & Haugen 2005, Sec. 4: the frame spin that the "spin-lever" matrix G gives to first
//    order). psi depends on the nodes only through d13 = x3 - x1, d24 = x4 - x2 and the mean edge
//    a = (x2 - x1 + x3 - x4) / 2: its gradient and Hessian come from a 9-variable jet of the
//    frame construction and -[psi]x = log(Rb^T R_c) = A - A^2/2 + O(3), A = Rb^T R_c - I;
//  - translations: u_d,a = Rb exp(-[psi]x) r_a - X0_a, r_a = x_a - c;
//  - rotations: by Baker-Campbell-Hausdorff, exp(-[psi]x) exp([phi_a]x) = exp([omega]x) with
//    omega = phi_a - psi - psi x phi_a / 2 + O(3), so theta_d,a = log(exp([w]x) Qb_a) with
//    w = Rb omega and Qb_a = Rb R_a R_0^T: a 3-variable jet in w gives the log map's first and
//    second derivatives (the "H" and its derivative of Felippa & Haugen / Nour-Omid & Rankin).
// Cost: about a tenth of the 12- and 15-variable jets of jet_kinematics, which stays as the
// oracle of the test CorotationalElement.FastKinematicsMatchJets.
using Mat3x12 = Eigen::Matrix<double, 3, 12>;

// dv/dx of the frame variables v = (d13, d24, a) with respect to the 12 node coordinates.
const Eigen::Matrix<double, 9, 12>& frame_variable_map() {
  static const Eigen::Matrix<double, 9, 12> L = [] {
    Eigen::Matrix<double, 9, 12> m = Eigen::Matrix<double, 9, 12>::Zero();
    for (int k = 0; k < 3; ++k) {
      m(k, 6 + k) = 1.0;  // d13 = x2 - x0 (0-based nodes)
      m(k, 0 + k) = -1.0;
      m(3 + k, 9 + k) = 1.0;  // d24 = x3 - x1
      m(3 + k, 3 + k) = -1.0;
      m(6 + k, 3 + k) = 0.5;  // a = (x1 - x0 + x2 - x3) / 2
      m(6 + k, 6 + k) = 0.5;
      m(6 + k, 0 + k) = -0.5;
      m(6 + k, 9 + k) = -0.5;
    }
    return m;
  }();
  return L;
}

inline Eigen::Matrix3d skew3(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

template <bool kSecond>
void fast_kinematics(const ElementFrame& frame0, const CorotationalNodes& nodes, const Mat24* K_local, Vec24& d,
                     Mat24& B, Mat24* K_geo) {
  // The force alone needs d and B (first derivatives): jets without Hessians then.
  using J9 = Jet<9, kSecond>;
  using J3 = Jet<3, kSecond>;
  const QuadXYZ& x = nodes.x;
  // Frame on the 9 frame variables.
  V3<J9> d13, d24, av;
  for (int k = 0; k < 3; ++k) {
    d13[k] = J9::variable(x(2, k) - x(0, k), k);
    d24[k] = J9::variable(x(3, k) - x(1, k), 3 + k);
    av[k] = J9::variable(0.5 * (x(1, k) - x(0, k) + x(2, k) - x(3, k)), 6 + k);
  }
  std::array<V3<J9>, 3> e;
  {
    const V3<J9> n = cross(d13, d24);
    e[2] = scaled(rsqrt(dot(n, n)), n);
    V3<J9> a = av - scaled(dot(av, e[2]), e[2]);
    e[0] = scaled(rsqrt(dot(a, a)), a);
    e[1] = cross(e[2], e[0]);
  }
  Eigen::Matrix3d Rb;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) Rb(i, k) = e[i][k].v;
  // A = Rb^T R_c - I (value zero), -[psi]x = A - A^2 / 2 to second order (skew part).
  J9 A[3][3];
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      J9 s = Rb(0, j) * e[0][k];
      s += Rb(1, j) * e[1][k];
      s += Rb(2, j) * e[2][k];
      s.v = 0.0;  // exactly I - I at the current point
      A[j][k] = s;
    }
  auto A2 = [&](int j, int k) {  // (A^2)_jk: value and gradient vanish, only the Hessian is left
    J9 r(0.0);
    if constexpr (kSecond)
      for (int l = 0; l < 3; ++l) {
        r.H.noalias() += A[j][l].g * A[l][k].g.transpose();
        r.H.noalias() += A[l][k].g * A[j][l].g.transpose();
      }
    return r;
  };
  // psi = -vee(skew(A - A^2/2)), vee(S) = (S_21, S_02, S_10); to first order -vee(skew(A)).
  J9 psi[3];
  {
    const int jk[3][2] = {{2, 1}, {0, 2}, {1, 0}};
    for (int c = 0; c < 3; ++c) {
      const int j = jk[c][0], k = jk[c][1];
      if constexpr (kSecond) {
        const J9 Ljk = A[j][k] - 0.5 * A2(j, k), Lkj = A[k][j] - 0.5 * A2(k, j);
        psi[c] = -0.5 * (Ljk - Lkj);
      } else {
        psi[c] = -0.5 * (A[j][k] - A[k][j]);
      }
    }
  }
  Eigen::Matrix<double, 3, 9> Jpsi9;
  for (int c = 0; c < 3; ++c) Jpsi9.row(c) = psi[c].g.transpose();
  const Mat3x12 Jpsi = Jpsi9 * frame_variable_map();

  B.setZero();
  // Translations.
  const Eigen::Vector3d c = 0.25 * (x.row(0) + x.row(1) + x.row(2) + x.row(3)).transpose();
  Eigen::Vector3d rb[4];
  const Mat3x12 RbJpsi = Rb * Jpsi;
  for (int a = 0; a < 4; ++a) {
    rb[a] = x.row(a).transpose() - c;
    const Eigen::Vector3d X0(frame0.xy(a, 0), frame0.xy(a, 1), frame0.warp_m(a));
    d.segment<3>(6 * a) = Rb * rb[a] - X0;
    // B_t,a = Rb (J_r,a + [r_a]x Jpsi), J_r,a = (delta_ab - 1/4) I.
    const Mat3x12 Bt = Rb * (skew3(rb[a]) * Jpsi);
    for (int b = 0; b < 4; ++b) {
      const double wab = (a == b ? 0.75 : -0.25);
      for (int k = 0; k < 3; ++k) B.block<3, 3>(6 * a, 6 * b).col(k) = Bt.col(3 * b + k) + wab * Rb.col(k);
    }
  }
  // Rotations: Theta_a(w) = log(exp([w]x) Qb_a), jets in w.
  Eigen::Matrix3d g[4];
  Eigen::Matrix3d Hth[4][3];
  for (int a = 0; a < 4; ++a) {
    const Eigen::Matrix3d Qb = Rb * nodes.R[a] * frame0.R.transpose();
    const J3 p[3] = {J3::variable(0.0, 0), J3::variable(0.0, 1), J3::variable(0.0, 2)};
    // E = I + [w]x + [w]x^2 / 2: entries of [w]x^2 = w w^T - |w|^2 I.
    std::array<V3<J3>, 3> E;
    const J3 w2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    const V3<J3> S[3] = {{J3(0.0), -p[2], p[1]}, {p[2], J3(0.0), -p[0]}, {-p[1], p[0], J3(0.0)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        J3 s2 = p[i] * p[j];
        if (i == j) s2 = s2 - w2;
        E[i][j] = S[i][j] + 0.5 * s2;
        if (i == j) E[i][j].v += 1.0;
      }
    std::array<V3<J3>, 3> Q;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        J3 s = Qb(0, j) * E[i][0];
        s += Qb(1, j) * E[i][1];
        s += Qb(2, j) * E[i][2];
        Q[i][j] = s;
      }
    const V3<J3> th = rotation_log_jet(Q);
    for (int i = 0; i < 3; ++i) {
      d(6 * a + 3 + i) = th[i].v;
      g[a].row(i) = th[i].g.transpose();
      if constexpr (kSecond) Hth[a][i] = th[i].H;
    }
    // B_theta,a = g_a J_w,a, J_w,a = Rb (E_a - Jpsi).
    const Eigen::Matrix3d gRb = g[a] * Rb;
    const Mat3x12 Bx = -(g[a] * RbJpsi);
    for (int b = 0; b < 4; ++b) B.block<3, 3>(6 * a + 3, 6 * b) = Bx.middleCols<3>(3 * b);
    B.block<3, 3>(6 * a + 3, 6 * a + 3) = gRb;
  }
  if constexpr (kSecond) {
    const Vec24 lambda = (*K_local) * d;  // f_l
    K_geo->setZero();
    Mat12 TT = Mat12::Zero();
    Eigen::Matrix3d Spsi = Eigen::Matrix3d::Zero();
    Eigen::Vector3d kappa = Eigen::Vector3d::Zero();
    // Translations: mu_a = Rb^T lambda_t,a (global).
    Eigen::Vector3d mu[4], mu_mean = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      mu[a] = Rb.transpose() * lambda.segment<3>(6 * a);
      mu_mean += 0.25 * mu[a];
      // mu . psi x (psi x r) = psi^T (sym(mu r^T) - (mu . r) I) psi.
      Spsi += 0.5 * (mu[a] * rb[a].transpose() + rb[a] * mu[a].transpose()) - mu[a].dot(rb[a]) * Eigen::Matrix3d::Identity();
      kappa -= rb[a].cross(mu[a]);
    }
    // -2 mu . (dpsi x dr): -(P + P^T), rows 3b of P = [mu_b - mu_mean]x Jpsi.
    Mat12 P;
    for (int b = 0; b < 4; ++b) P.middleRows<3>(3 * b) = skew3(mu[b] - mu_mean) * Jpsi;
    TT -= P + P.transpose();
    for (int a = 0; a < 4; ++a) {
      const Eigen::Vector3d lt = lambda.segment<3>(6 * a + 3);
      const Eigen::Matrix3d Hl = lt(0) * Hth[a][0] + lt(1) * Hth[a][1] + lt(2) * Hth[a][2];
      const Eigen::Matrix3d Hg = Rb.transpose() * Hl * Rb;  // in global spin components
      const Eigen::Vector3d nu = Rb.transpose() * (g[a].transpose() * lt);
      Spsi += Hg;
      kappa -= nu;
      // (phi_a, x) block: -(Hg + [nu]x / 2) Jpsi, and its transpose.
      const Mat3x12 X = -((Hg + 0.5 * skew3(nu)) * Jpsi);
      for (int b = 0; b < 4; ++b) {
        K_geo->block<3, 3>(6 * a + 3, 6 * b) += X.middleCols<3>(3 * b);
        K_geo->block<3, 3>(6 * b, 6 * a + 3) += X.middleCols<3>(3 * b).transpose();
      }
      K_geo->block<3, 3>(6 * a + 3, 6 * a + 3) += Hg;
    }
    TT.noalias() += Jpsi.transpose() * Spsi * Jpsi;
    const Eigen::Matrix<double, 9, 9> Hk = kappa(0) * psi[0].H + kappa(1) * psi[1].H + kappa(2) * psi[2].H;
    TT.noalias() += frame_variable_map().transpose() * Hk * frame_variable_map();
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) K_geo->block<3, 3>(6 * a, 6 * b) += TT.block<3, 3>(3 * a, 3 * b);
  }
}

}  // namespace

Vec24 corotational_deformation(const ElementFrame& frame0, const CorotationalNodes& nodes) {
  Vec24 d;
  Mat24 B;
  fast_kinematics<false>(frame0, nodes, nullptr, d, B, nullptr);
  return d;
}

namespace {

// K += B^T K_l B using the structure of B: the translation rows (6a..6a+2) depend on the 12
// translations only, the rotation rows of node a on the translations and on node a's own
// rotation increment (3 x 3 block G_a). Half the flops of the dense 24 x 24 x 24 products.
void add_material_stiffness(const Mat24& Kl, const Mat24& B, Mat24& K) {
  Eigen::Matrix<double, 24, 12> BT;
  for (int j = 0; j < 12; ++j) BT.col(j) = B.col(translation_dof(j));
  const Eigen::Matrix<double, 24, 12> KBT = Kl * BT;
  const Mat12 KTT = BT.transpose() * KBT;
  Eigen::Matrix3d G[4];
  for (int a = 0; a < 4; ++a) G[a] = B.block<3, 3>(6 * a + 3, 6 * a + 3);
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) K.block<3, 3>(6 * a, 6 * b) += KTT.block<3, 3>(3 * a, 3 * b);
    // (rotation a, translation) block: G_a^T (K_l B_T)_{rot a} + B_T^T K_l (0, G_a) = the same, both sides.
    const Eigen::Matrix<double, 3, 12> X = G[a].transpose() * KBT.middleRows<3>(6 * a + 3);
    for (int b = 0; b < 4; ++b) {
      K.block<3, 3>(6 * a + 3, 6 * b) += X.middleCols<3>(3 * b);
      K.block<3, 3>(6 * b, 6 * a + 3) += X.middleCols<3>(3 * b).transpose();
    }
    for (int b = 0; b < 4; ++b)
      K.block<3, 3>(6 * a + 3, 6 * b + 3).noalias() += G[a].transpose() * Kl.block<3, 3>(6 * a + 3, 6 * b + 3) * G[b];
  }
}

template <bool kJets>
double element(const ElementFrame& frame0, const Mat24& K_local, const CorotationalNodes& nodes, Vec24& f, Mat24* K,
               Mat24* B_out, bool spin_correction) {
  Vec24 d;
  Mat24 B;
  if (K) {  // K holds the stress-stiffening part
    if constexpr (kJets) jet_kinematics<true>(frame0, nodes, &K_local, d, B, K);
    else fast_kinematics<true>(frame0, nodes, &K_local, d, B, K);
  } else {
    if constexpr (kJets) jet_kinematics<false>(frame0, nodes, nullptr, d, B, nullptr);
    else fast_kinematics<false>(frame0, nodes, nullptr, d, B, nullptr);
  }
  const Vec24 fl = K_local * d;
  f.noalias() = B.transpose() * fl;
  if (K) {
    if constexpr (kJets) {
      const Mat24 KlB = K_local * B;
      K->noalias() += B.transpose() * KlB;
    } else {
      add_material_stiffness(K_local, B, *K);
    }
    for (int a = 0; a < 4 && spin_correction; ++a) {
      const Eigen::Vector3d m = f.segment<3>(6 * a + 3);
      // -1/2 [m]x on the rotation block of node a.
      (*K)(6 * a + 3, 6 * a + 4) += 0.5 * m.z();
      (*K)(6 * a + 3, 6 * a + 5) -= 0.5 * m.y();
      (*K)(6 * a + 4, 6 * a + 3) -= 0.5 * m.z();
      (*K)(6 * a + 4, 6 * a + 5) += 0.5 * m.x();
      (*K)(6 * a + 5, 6 * a + 3) += 0.5 * m.y();
      (*K)(6 * a + 5, 6 * a + 4) -= 0.5 * m.x();
    }
  }
  if (B_out) *B_out = B;
  return 0.5 * d.dot(fl);
}

}  // namespace

double corotational_element(const ElementFrame& frame0, const Mat24& K_local, const CorotationalNodes& nodes,
                            Vec24& f, Mat24* K, Mat24* B_out, bool spin_correction) {
  return element<false>(frame0, K_local, nodes, f, K, B_out, spin_correction);
}

double corotational_element_jets(const ElementFrame& frame0, const Mat24& K_local, const CorotationalNodes& nodes,
                                 Vec24& f, Mat24* K, Mat24* B_out, bool spin_correction) {
  return element<true>(frame0, K_local, nodes, f, K, B_out, spin_correction);
}

}  // namespace aero::structure
