#include "structure_node/core/shell_element.hpp"

#include "structure_node/core/bilinear_quad.hpp"
#include "structure_node/core/membrane_qm6.hpp"
#include "structure_node/core/plate_dkq.hpp"

namespace aero::structure {

namespace {

// Rigid-link (warping) transformation applied in place: K <- W^T K W, with
//   u_p = u_a - h theta_y,  v_p = v_a + h theta_x   (u_p = u_a - h theta x e3).
void apply_warping_links(const Eigen::Vector4d& h, Mat24& K) {
  if (h.cwiseAbs().maxCoeff() == 0.0) return;
  // W = I + sum_a ( -h_a e_{6a} e_{6a+4}^T + h_a e_{6a+1} e_{6a+3}^T ).
  // K W: column 6a+4 += -h_a col 6a, column 6a+3 += h_a col 6a+1.
  for (int a = 0; a < 4; ++a) {
    K.col(6 * a + 4) -= h(a) * K.col(6 * a);
    K.col(6 * a + 3) += h(a) * K.col(6 * a + 1);
  }
  // W^T (K W): row 6a+4 += -h_a row 6a, row 6a+3 += h_a row 6a+1.
  for (int a = 0; a < 4; ++a) {
    K.row(6 * a + 4) -= h(a) * K.row(6 * a);
    K.row(6 * a + 3) += h(a) * K.row(6 * a + 1);
  }
}

}  // namespace

Mat24 shell_local_stiffness(const ElementFrame& frame, const ShellMaterial& m, const ShellElementOptions& opt) {
  const Eigen::Matrix3d C = plane_stress_matrix(m);
  const double t = m.thickness_m;
  const Mat12 Km = qm6_drilling_membrane_stiffness(frame.xy, C, t, m.shear_modulus_pa(), opt.drilling_factor);
  const Mat12 Kb = dkq_stiffness(frame.xy, (t * t * t / 12.0) * C);
  Mat24 K = Mat24::Zero();
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          K(membrane_dof(a, i), membrane_dof(b, j)) = Km(3 * a + i, 3 * b + j);
          K(bending_dof(a, i), bending_dof(b, j)) = Kb(3 * a + i, 3 * b + j);
        }
  apply_warping_links(frame.warp_m, K);
  return K;
}

Mat24 shell_local_mass(const ElementFrame& frame, const ShellMaterial& m, MassKind kind) {
  const double t = m.thickness_m;
  const double rho_t = m.density_kg_m3 * t;
  const double rho_i = m.density_kg_m3 * t * t * t / 12.0;  // rotary inertia per area [kg]
  Mat24 M = Mat24::Zero();
  const DkqInterpolation h = dkq_interpolation(frame.xy);
  for (int gi = 0; gi < 2; ++gi) {
    for (int gj = 0; gj < 2; ++gj) {
      const double xi = (gi == 0 ? -kGauss2 : kGauss2);
      const double eta = (gj == 0 ? -kGauss2 : kGauss2);
      const BilinearPoint p = bilinear_point(frame.xy, xi, eta);
      const double dA = p.detJ;
      if (kind == MassKind::lumped) {
        for (int a = 0; a < 4; ++a) {
          const double wa = p.N(a) * dA;  // int N_a dA
          for (int s = 0; s < 3; ++s) M(6 * a + s, 6 * a + s) += rho_t * wa;
          for (int s = 3; s < 6; ++s) M(6 * a + s, 6 * a + s) += rho_i * wa;
        }
        continue;
      }
      const Eigen::Matrix4d NN = p.N * p.N.transpose() * dA;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          for (int s = 0; s < 3; ++s) M(6 * a + s, 6 * b + s) += rho_t * NN(a, b);
          M(6 * a + 5, 6 * b + 5) += rho_i * NN(a, b);
        }
      Eigen::Matrix<double, 1, 8> N8;
      Eigen::Matrix<double, 2, 8> dN8;
      serendipity8(xi, eta, N8, dN8);
      const Eigen::Matrix<double, 1, 12> Hx = N8.lazyProduct(h.Ax), Hy = N8.lazyProduct(h.Ay);
      const Mat12 Mr = (rho_i * dA) * (Hx.transpose().lazyProduct(Hx) + Hy.transpose().lazyProduct(Hy));
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M(bending_dof(a, i), bending_dof(b, j)) += Mr(3 * a + i, 3 * b + j);
    }
  }
  return M;
}

Mat24 to_global(const ElementFrame& frame, const Mat24& K_local) {
  // K_g = T^T K_l T in two passes over 3-column / 3-row strips (T = diag(R, ..., R)).
  const Eigen::Matrix3d& R = frame.R;
  const Eigen::Matrix3d Rt = R.transpose();
  Mat24 KT, K;
  for (int J = 0; J < 8; ++J) KT.middleCols<3>(3 * J).noalias() = K_local.middleCols<3>(3 * J).lazyProduct(R);
  for (int I = 0; I < 8; ++I) K.middleRows<3>(3 * I).noalias() = Rt.lazyProduct(KT.middleRows<3>(3 * I));
  return K;
}

Vec24 to_local(const ElementFrame& frame, const Vec24& u_global) {
  Vec24 u;
  for (int I = 0; I < 8; ++I) u.segment<3>(3 * I).noalias() = frame.R * u_global.segment<3>(3 * I);
  return u;
}

}  // namespace aero::structure
