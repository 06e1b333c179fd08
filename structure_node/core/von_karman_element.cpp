#include "von_karman_element.hpp"

#include "bilinear_quad.hpp"

namespace aero::structure {

double von_karman_element(const ElementFrame& frame0, const Mat24& K_local, const ShellMaterial& m, const Vec24& q_l,
                          Vec24& f_l, Mat24* K_t) {
  const Eigen::Matrix3d tC = m.thickness_m * plane_stress_matrix(m);
  f_l.noalias() = K_local * q_l;
  double energy = 0.5 * q_l.dot(f_l);
  if (K_t) *K_t = K_local;
  Eigen::Vector4d w, u, v;
  for (int a = 0; a < 4; ++a) {
    u(a) = q_l(6 * a);
    v(a) = q_l(6 * a + 1);
    w(a) = q_l(6 * a + 2);
  }
  for (int gi = 0; gi < 2; ++gi)
    for (int gj = 0; gj < 2; ++gj) {
      const BilinearPoint p = bilinear_point(frame0.xy, gi ? kGauss2 : -kGauss2, gj ? kGauss2 : -kGauss2);
      const Eigen::Vector4d Nx = p.dN.row(0).transpose(), Ny = p.dN.row(1).transpose();
      const double wx = Nx.dot(w), wy = Ny.dot(w);
      const Eigen::Vector3d eL(Nx.dot(u), Ny.dot(v), Ny.dot(u) + Nx.dot(v));
      const Eigen::Vector3d eN(0.5 * wx * wx, 0.5 * wy * wy, wx * wy);
      const Eigen::Vector3d n_nl = tC * eN;          // membrane force of eps_N [N/m]
      const Eigen::Vector3d n_tot = tC * (eL + eN);  // total membrane force [N/m]
      energy += p.detJ * (eL.dot(n_nl) + 0.5 * eN.dot(n_nl));
      // d eps_L / d(u_a, v_a): rows (u_x, v_y, u_y + v_x). d eps_N / d w_a = G.
      Eigen::Matrix<double, 3, 8> Bm = Eigen::Matrix<double, 3, 8>::Zero();
      Eigen::Matrix<double, 3, 4> G;
      for (int a = 0; a < 4; ++a) {
        Bm(0, 2 * a) = Nx(a);
        Bm(1, 2 * a + 1) = Ny(a);
        Bm(2, 2 * a) = Ny(a);
        Bm(2, 2 * a + 1) = Nx(a);
        G(0, a) = wx * Nx(a);
        G(1, a) = wy * Ny(a);
        G(2, a) = wx * Ny(a) + wy * Nx(a);
      }
      const Eigen::Matrix<double, 8, 1> fu = p.detJ * Bm.transpose() * n_nl;
      const Eigen::Vector4d fw = p.detJ * G.transpose() * n_tot;
      for (int a = 0; a < 4; ++a) {
        f_l(6 * a) += fu(2 * a);
        f_l(6 * a + 1) += fu(2 * a + 1);
        f_l(6 * a + 2) += fw(a);
      }
      if (!K_t) continue;
      const Eigen::Matrix<double, 8, 4> Kuw = p.detJ * Bm.transpose() * tC * G;
      // G^T tC G + the stress stiffening of the total membrane force n_tot.
      const Eigen::Matrix4d Kww = p.detJ * (G.transpose() * tC * G + n_tot(0) * Nx * Nx.transpose() +
                                            n_tot(1) * Ny * Ny.transpose() +
                                            n_tot(2) * (Nx * Ny.transpose() + Ny * Nx.transpose()));
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          (*K_t)(6 * a + 2, 6 * b + 2) += Kww(a, b);
          for (int s = 0; s < 2; ++s) {
            (*K_t)(6 * a + s, 6 * b + 2) += Kuw(2 * a + s, b);
            (*K_t)(6 * b + 2, 6 * a + s) += Kuw(2 * a + s, b);
          }
        }
    }
  return energy;
}

}  // namespace aero::structure
