#pragma once
// Unstructured quadrilateral meshes of the wing planform with Gmsh's C++ API (libgmsh): built-in
// ("geo") kernel, Frontal-Delaunay triangles, Blossom recombination of every triangle. The uniform
// target size h is adjusted until the element count is close to the request.
#include "common/geometry/wing_planform.hpp"
#include "structure_node/core/shell_mesh.hpp"

namespace aero::structure::io {

struct GmshMeshReport {
  int requested = 0;
  int elements = 0;     ///< element count of the mesh returned
  double size_m = 0.0;  ///< Gmsh characteristic length used [m]
  int attempts = 0;
};

/// A quad mesh of the planform in z = 0 with about `target_elements` elements (the count of the
/// best of a few size iterations), root nodes (y = 0) clamped, quads counter-clockwise from +z.
/// Throws std::runtime_error when Gmsh fails or leaves triangles.
ShellMesh gmsh_wing_mesh(const geometry::CroppedDeltaPlanform& planform, int target_elements,
                         GmshMeshReport* report = nullptr);

}  // namespace aero::structure::io
