#pragma once
// Reader of Gmsh MSH 4.1 ASCII meshes of quadrilateral shells (own parser; format: Gmsh reference
// manual, section "MSH file format", version 4.1): $Nodes and $Elements blocks, four-node quads
// (element type 3) kept, points (15) and lines (1) ignored, anything else rejected.
#include <istream>
#include <string>

#include "structure_node/core/shell_mesh.hpp"

namespace aero::structure::io {

/// Reads `path`. Quads are reoriented counter-clockwise seen from +z. Throws std::runtime_error
/// naming the file and the line when the file cannot be read, is not MSH 4.1 ASCII, or holds
/// elements other than quads (triangles: recombine the mesh into quads).
ShellMesh read_msh(const std::string& path);
ShellMesh read_msh(std::istream& in, const std::string& name);

/// Writes a mesh as MSH 4.1 ASCII (one surface entity), atomically.
void write_msh(const std::string& path, const ShellMesh& mesh);

/// Makes every quad counter-clockwise seen from +z (normal with a positive z component).
void orient_quads_up(ShellMesh& mesh);

}  // namespace aero::structure::io
