#pragma once
// A shell structure of flat four-node elements: mesh, material, element options, DOF map, element
// frames and the assembly pattern, all built once; assembles K and M of the free DOFs and
// consistent load vectors.
#include <vector>

#include "structure_node/core/dof_map.hpp"
#include "structure_node/core/element_frame.hpp"
#include "structure_node/core/shell_element.hpp"
#include "structure_node/core/shell_mesh.hpp"
#include "structure_node/core/sparse_assembler.hpp"

namespace aero::structure {

class LinearShellModel {
 public:
  /// Validates the material and the mesh (every element must have a positive Jacobian at its
  /// Gauss points; throws std::invalid_argument naming the element otherwise). `dofs` must be
  /// numbered.
  LinearShellModel(ShellMesh mesh, ShellMaterial material, ShellElementOptions options, DofMap dofs);

  /// The usual case: the mesh's clamped_nodes fixed, everything else free.
  static LinearShellModel clamped(ShellMesh mesh, ShellMaterial material, ShellElementOptions options);

  /// K (free DOFs, global frame) [N/m, N, N m]. K must have the pattern of make_matrix().
  void assemble_stiffness(SparseMatrix& K) const;
  /// M (free DOFs, global frame) [kg, kg m, kg m^2].
  void assemble_mass(SparseMatrix& M) const;
  /// Uniform pressure jump p [Pa] acting along each element's normal e3 (lower minus upper
  /// surface pressure: p > 0 pushes the flat wing in +z): nodal forces p int N_a dA e3 (bilinear
  /// N; no nodal moments). Free-DOF vector [N].
  [[nodiscard]] Eigen::VectorXd pressure_load(double p_pa) const;
  /// Uniform load per unit area q [Pa] in a fixed global direction (e.g. self-weight), nodal
  /// forces q int N_a dA. Free-DOF vector [N].
  [[nodiscard]] Eigen::VectorXd area_load(const Eigen::Vector3d& q_pa) const;

  [[nodiscard]] SparseMatrix make_matrix() const { return assembler_.make_matrix(); }
  [[nodiscard]] const ShellMesh& mesh() const { return mesh_; }
  [[nodiscard]] const ShellMaterial& material() const { return material_; }
  [[nodiscard]] const ShellElementOptions& options() const { return options_; }
  [[nodiscard]] const DofMap& dofs() const { return dofs_; }
  [[nodiscard]] const std::vector<ElementFrame>& frames() const { return frames_; }
  [[nodiscard]] const SparseAssembler& assembler() const { return assembler_; }
  /// Total mass rho t A [kg].
  [[nodiscard]] double total_mass_kg() const;

 private:
  ShellMesh mesh_;
  ShellMaterial material_;
  ShellElementOptions options_;
  DofMap dofs_;
  std::vector<ElementFrame> frames_;
  std::vector<Eigen::Vector4d> nodal_areas_;  ///< int N_a dA of each element [m^2]
  SparseAssembler assembler_;
};

}  // namespace aero::structure
