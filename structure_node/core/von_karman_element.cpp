#include "structure_node/core/von_karman_element.hpp"

#include "structure_node/core/bilinear_quad.hpp"
#include "structure_node/core/membrane_qm6.hpp"

namespace aero::structure {

double von_karman_element(const ElementFrame& frame0, const Mat24& K_local, const ShellMaterial& m, const Vec24& q_l,
                          Vec24& f_l, Mat24* K_t) {
  const Eigen::Matrix3d C = plane_stress_matrix(m);
  const Eigen::Matrix3d tC = m.thickness_m * C;
  f_l.noalias() = K_local * q_l;
  double energy = 0.5 * q_l.dot(f_l);
  if (K_t) *K_t = K_local;
  Eigen::Vector4d detJ;
  // Condensed QM6 strain operators: the membrane strain of K_local's energy (see the header).
  const std::array<Eigen::Matrix<double, 3, 8>, 4> Bq = qm6_condensed_strain(frame0.xy, C, detJ);
  const Eigen::Vector4d& h = frame0.warp_m;
  Eigen::Vector4d w;
  for (int a = 0; a < 4; ++a) w(a) = q_l(6 * a + 2);
  for (int g = 0; g < 4; ++g) {
    const BilinearPoint p = bilinear_point(frame0.xy, (g / 2) ? kGauss2 : -kGauss2, (g % 2) ? kGauss2 : -kGauss2);
    const double dA = detJ(g);  // unit Gauss weights
    // Membrane strain operator on the 24 element DOFs: the QM6 strain of the mean-plane
    // displacements u_p = u - h theta_y, v_p = v + h theta_x (the warping links of shell_element.hpp).
    Eigen::Matrix<double, 3, 24> Bm = Eigen::Matrix<double, 3, 24>::Zero();
    for (int a = 0; a < 4; ++a) {
      Bm.col(6 * a) = Bq[g].col(2 * a);
      Bm.col(6 * a + 1) = Bq[g].col(2 * a + 1);
      Bm.col(6 * a + 3) = h(a) * Bq[g].col(2 * a + 1);
      Bm.col(6 * a + 4) = -h(a) * Bq[g].col(2 * a);
    }
    const Eigen::Vector4d Nx = p.dN.row(0).transpose(), Ny = p.dN.row(1).transpose();
    const double wx = Nx.dot(w), wy = Ny.dot(w);
    const Eigen::Vector3d eL = Bm * q_l;
    const Eigen::Vector3d eN(0.5 * wx * wx, 0.5 * wy * wy, wx * wy);
    const Eigen::Vector3d n_nl = tC * eN;          // membrane force of eps_N [N/m]
    const Eigen::Vector3d n_tot = tC * (eL + eN);  // total membrane force [N/m]
    energy += dA * (eL.dot(n_nl) + 0.5 * eN.dot(n_nl));
    // d eps_N / d w_a = G.
    Eigen::Matrix<double, 3, 4> G;
    for (int a = 0; a < 4; ++a) {
      G(0, a) = wx * Nx(a);
      G(1, a) = wy * Ny(a);
      G(2, a) = wx * Ny(a) + wy * Nx(a);
    }
    f_l.noalias() += dA * Bm.transpose() * n_nl;
    const Eigen::Vector4d fw = dA * G.transpose() * n_tot;
    for (int a = 0; a < 4; ++a) f_l(6 * a + 2) += fw(a);
    if (!K_t) continue;
    const Eigen::Matrix<double, 24, 4> Kmw = dA * Bm.transpose() * (tC * G);
    // G^T tC G + the stress stiffening of the total membrane force n_tot.
    const Eigen::Matrix4d Kww = dA * (G.transpose() * tC * G + n_tot(0) * Nx * Nx.transpose() +
                                      n_tot(1) * Ny * Ny.transpose() +
                                      n_tot(2) * (Nx * Ny.transpose() + Ny * Nx.transpose()));
    for (int b = 0; b < 4; ++b) {
      K_t->col(6 * b + 2) += Kmw.col(b);
      K_t->row(6 * b + 2) += Kmw.col(b).transpose();
      for (int a = 0; a < 4; ++a) (*K_t)(6 * a + 2, 6 * b + 2) += Kww(a, b);
    }
  }
  return energy;
}

}  // namespace aero::structure
