#include "structure_node/core/shell_mesh.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace aero::structure {

Eigen::Matrix<double, 4, 3> ShellMesh::element_nodes(int e) const {
  Eigen::Matrix<double, 4, 3> X;
  for (int a = 0; a < 4; ++a) X.row(a) = nodes_m[quads[e][a]].transpose();
  return X;
}

void ShellMesh::validate() const {
  const int n = n_nodes();
  for (int e = 0; e < n_elements(); ++e) {
    for (int a = 0; a < 4; ++a) {
      const int v = quads[e][a];
      if (v < 0 || v >= n) {
        std::ostringstream o;
        o << "shell mesh: element " << e << " refers to node " << v << ", but the mesh has " << n << " nodes";
        throw std::invalid_argument(o.str());
      }
      for (int b = 0; b < a; ++b)
        if (quads[e][b] == v) {
          std::ostringstream o;
          o << "shell mesh: element " << e << " repeats node " << v << " (degenerate quad)";
          throw std::invalid_argument(o.str());
        }
    }
  }
  for (int v : clamped_nodes)
    if (v < 0 || v >= n) throw std::invalid_argument("shell mesh: clamped node index out of range");
}

ShellMesh matched_wing_mesh(const geometry::CroppedDeltaPlanform& planform, const geometry::SurfaceDistribution& dist) {
  const std::vector<geometry::SurfacePoint> pts = geometry::wing_surface_points(planform, dist);
  ShellMesh m;
  m.n_chord = dist.n_chord;
  m.n_span = dist.n_span;
  m.nodes_m.reserve(pts.size());
  for (const auto& p : pts) m.nodes_m.emplace_back(p.x_m, p.y_m, 0.0);
  const int nc = dist.n_chord;
  for (int j = 0; j + 1 < dist.n_span; ++j)
    for (int i = 0; i + 1 < nc; ++i)
      m.quads.push_back({j * nc + i, j * nc + i + 1, (j + 1) * nc + i + 1, (j + 1) * nc + i});
  for (int i = 0; i < nc; ++i) m.clamped_nodes.push_back(i);  // root j = 0
  return m;
}

ShellMesh rectangle_mesh(double lx_m, double ly_m, int nx, int ny) {
  ShellMesh m;
  m.n_chord = nx + 1;
  m.n_span = ny + 1;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes_m.emplace_back(lx_m * i / nx, ly_m * j / ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({j * (nx + 1) + i, j * (nx + 1) + i + 1, (j + 1) * (nx + 1) + i + 1, (j + 1) * (nx + 1) + i});
  return m;
}

int tip_trailing_edge_node(const ShellMesh& mesh, const geometry::CroppedDeltaPlanform& planform) {
  const Eigen::Vector3d target(planform.x_te(planform.semispan_m), planform.semispan_m, 0.0);
  int best = -1;
  double d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < mesh.n_nodes(); ++v) {
    const double dv = (mesh.nodes_m[v] - target).norm();
    if (dv < d) {
      d = dv;
      best = v;
    }
  }
  return best;
}

std::vector<int> nodes_on_root(const ShellMesh& mesh, double tol_m) {
  std::vector<int> r;
  for (int v = 0; v < mesh.n_nodes(); ++v)
    if (std::abs(mesh.nodes_m[v].y()) <= tol_m) r.push_back(v);
  return r;
}

}  // namespace aero::structure
