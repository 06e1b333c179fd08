#include "structure_node/core/linear_shell_model.hpp"

#include <sstream>
#include <string>
#include <stdexcept>

#include "structure_node/core/bilinear_quad.hpp"

namespace aero::structure {

namespace {
DofMap numbered(DofMap d) {
  d.number();
  return d;
}
// Validates the mesh and its DOF map before the assembler is built from them.
const std::vector<std::array<int, 4>>& checked_quads(const ShellMesh& mesh, const DofMap& dofs) {
  mesh.validate();
  if (dofs.n_nodes() != mesh.n_nodes())
    throw std::invalid_argument("shell model: the DOF map has " + std::to_string(dofs.n_nodes()) +
                                " nodes but the mesh has " + std::to_string(mesh.n_nodes()));
  return mesh.quads;
}
}  // namespace

LinearShellModel::LinearShellModel(ShellMesh mesh, ShellMaterial material, ShellElementOptions options, DofMap dofs)
    : mesh_(std::move(mesh)),
      material_(material),
      options_(options),
      dofs_(std::move(dofs)),
      assembler_(checked_quads(mesh_, dofs_), dofs_) {
  material_.validate();
  if (!(options_.drilling_factor > 0.0))
    throw std::invalid_argument("shell element: the drilling stiffness factor must be > 0");
  frames_.reserve(mesh_.quads.size());
  nodal_areas_.reserve(mesh_.quads.size());
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    frames_.push_back(flat_element_frame(mesh_.element_nodes(e)));
    Eigen::Vector4d na = Eigen::Vector4d::Zero();
    for (int gi = 0; gi < 2; ++gi)
      for (int gj = 0; gj < 2; ++gj) {
        const BilinearPoint p = bilinear_point(frames_.back().xy, gi ? kGauss2 : -kGauss2, gj ? kGauss2 : -kGauss2);
        if (!(p.detJ > 0.0)) {
          std::ostringstream o;
          o << "shell mesh: element " << e << " (nodes " << mesh_.quads[e][0] << " " << mesh_.quads[e][1] << " "
            << mesh_.quads[e][2] << " " << mesh_.quads[e][3] << ") has a non-positive Jacobian " << p.detJ
            << " m^2 at a Gauss point: it is inverted, degenerate or too distorted";
          throw std::invalid_argument(o.str());
        }
        na += p.N * p.detJ;
      }
    nodal_areas_.push_back(na);
  }
}

LinearShellModel LinearShellModel::clamped(ShellMesh mesh, ShellMaterial material, ShellElementOptions options) {
  DofMap d(mesh.n_nodes());
  for (int v : mesh.clamped_nodes) d.clamp(v);
  return LinearShellModel(std::move(mesh), material, options, numbered(std::move(d)));
}

void LinearShellModel::assemble_stiffness(SparseMatrix& K) const {
  SparseAssembler::zero(K);
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    const Mat24 Kl = shell_local_stiffness(frames_[e], material_, options_);
    assembler_.add(K, e, to_global(frames_[e], Kl));
  }
}

void LinearShellModel::assemble_mass(SparseMatrix& M) const {
  SparseAssembler::zero(M);
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    const Mat24 Ml = shell_local_mass(frames_[e], material_, options_.mass);
    assembler_.add(M, e, to_global(frames_[e], Ml));
  }
}

Eigen::VectorXd LinearShellModel::pressure_load(double p_pa) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.n_free());
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    const Eigen::Vector3d n = frames_[e].R.row(2).transpose();
    Vec24 fe = Vec24::Zero();
    for (int a = 0; a < 4; ++a) fe.segment<3>(6 * a) = p_pa * nodal_areas_[e](a) * n;
    assembler_.add(f, e, fe);
  }
  return f;
}

Eigen::VectorXd LinearShellModel::area_load(const Eigen::Vector3d& q_pa) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs_.n_free());
  for (int e = 0; e < mesh_.n_elements(); ++e) {
    Vec24 fe = Vec24::Zero();
    for (int a = 0; a < 4; ++a) fe.segment<3>(6 * a) = nodal_areas_[e](a) * q_pa;
    assembler_.add(f, e, fe);
  }
  return f;
}

double LinearShellModel::total_mass_kg() const {
  double a = 0.0;
  for (const auto& na : nodal_areas_) a += na.sum();
  return a * material_.density_kg_m3 * material_.thickness_m;
}

}  // namespace aero::structure
