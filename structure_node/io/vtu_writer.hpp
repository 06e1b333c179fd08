#pragma once
// VTK XML unstructured grid (.vtu, ASCII) of a shell mesh with point and cell data, for ParaView.
#include <string>
#include <vector>

#include "structure_node/core/shell_mesh.hpp"

namespace aero::structure::io {

/// A named data array: `components` values a point (or a cell), point-major.
struct VtuField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// Nodal displacement (3) and rotation (3) fields from a full 6-a-node vector [m, rad].
std::vector<VtuField> displacement_fields(const std::string& prefix, const Eigen::VectorXd& u_full);

/// Writes the quads as VTK_QUAD cells, atomically. Throws std::runtime_error on I/O failure or
/// when a field's size does not match the mesh.
void write_vtu(const std::string& path, const ShellMesh& mesh, const std::vector<VtuField>& point_data,
               const std::vector<VtuField>& cell_data = {});

}  // namespace aero::structure::io
