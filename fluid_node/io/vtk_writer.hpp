#pragma once
// VTK XML StructuredGrid of the flow for ParaView (ASCII): coordinates [m] and point data. One
// file of the whole grid (.vts), or, on several ranks, one piece per rank (.vts of a sub-box of
// the grid) and the parallel file that joins them (.pvts, "PStructuredGrid"). Format: VTK File
// Formats, "XML File Formats / Serial" (StructuredGrid: WholeExtent, Piece Extent) and
// "Parallel" (PStructuredGrid: PPointData, PPoints, one Piece Extent/Source per piece). Adjacent
// pieces share their common face of nodes (a structured piece's cells need the nodes on both
// sides), so the pieces' cells cover the grid once.
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace aero::fluid::io {

struct VtsField {
  std::string name;
  int ncomp = 1;             ///< 1 scalar, 3 vector
  std::vector<double> data;  ///< ncomp per node, node index i + ni (j + nj k) (of the file's extent)
};

/// A VTK extent: {i0, i1, j0, j1, k0, k1}, node indices, inclusive.
using VtkExtent = std::array<int, 6>;
/// The extent of a whole grid of n nodes.
[[nodiscard]] VtkExtent whole_extent(const std::array<int, 3>& n);

/// The whole grid of `n` nodes. Writes atomically. Throws std::runtime_error.
void write_vts(const std::string& path, const std::array<int, 3>& n, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields);
/// One piece: the nodes of `piece` (xyz and the fields over them) of a grid of extent `whole`.
void write_vts(const std::string& path, const VtkExtent& whole, const VtkExtent& piece, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields);

struct PvtsPiece {
  VtkExtent extent;
  std::string source;  ///< the piece's .vts, relative to the .pvts's folder
};
/// The parallel file of `pieces` (the fields' names and component counts from `fields`; their
/// data is not used). Writes atomically. Throws std::runtime_error.
void write_pvts(const std::string& path, const VtkExtent& whole, const std::vector<VtsField>& fields,
                const std::vector<PvtsPiece>& pieces);

}  // namespace aero::fluid::io
