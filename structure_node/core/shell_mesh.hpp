#pragma once
// Quadrilateral shell meshes: node coordinates, connectivity and the clamped (root) node set.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "common/geometry/wing_planform.hpp"

namespace aero::structure {

struct ShellMesh {
  std::vector<Eigen::Vector3d> nodes_m;   ///< node positions, global frame [m]
  std::vector<std::array<int, 4>> quads;  ///< node indices, counter-clockwise seen from +z (normal)
  std::vector<int> clamped_nodes;         ///< nodes with all six DOFs fixed (the wing root)
  int n_chord = 0;                        ///< structured meshes: nodes along the chord (0 otherwise)
  int n_span = 0;                         ///< structured meshes: nodes along the span (0 otherwise)

  [[nodiscard]] int n_nodes() const { return static_cast<int>(nodes_m.size()); }
  [[nodiscard]] int n_elements() const { return static_cast<int>(quads.size()); }
  /// Node coordinates of element e, one row a node [m].
  [[nodiscard]] Eigen::Matrix<double, 4, 3> element_nodes(int e) const;
  /// Throws std::invalid_argument naming the element when an index is out of range or repeated.
  void validate() const;
};

/// The matched wing mesh: its nodes are the wing-surface points of common/geometry
/// (wing_surface_points: node (i, j) has index j n_chord + i, so it coincides with the fluid grid's
/// surface point), quads between neighbours (i, j), (i+1, j), (i+1, j+1), (i, j+1), and the root
/// j = 0 clamped. (n_chord - 1)(n_span - 1) elements.
ShellMesh matched_wing_mesh(const geometry::CroppedDeltaPlanform& planform, const geometry::SurfaceDistribution& dist);

/// A structured nx x ny mesh of the rectangle [0, lx] x [0, ly] in z = 0 (no clamped nodes).
ShellMesh rectangle_mesh(double lx_m, double ly_m, int nx, int ny);

/// The node nearest to the trailing edge of the tip, (x_TE(b), b, 0) [m].
int tip_trailing_edge_node(const ShellMesh& mesh, const geometry::CroppedDeltaPlanform& planform);

/// Nodes with |y| <= tol_m (the root chord), for meshes read from files.
std::vector<int> nodes_on_root(const ShellMesh& mesh, double tol_m);

}  // namespace aero::structure
