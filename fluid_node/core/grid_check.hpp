#pragma once
// Geometry checks of a grid read from a file against the grid the case describes: a grid of
// another wing (scaled, moved), or one whose planes are out of order, is refused before the flow
// is solved on it.
//
//  1. Orientation: at each of the 8 corners of every cell the triple product of its three edges
//     (i, j, k directions) has the sign of the reference grid's first cell and is nonzero. Two
//     planes swapped or a fold turn a cell inside out (negative volume), which this catches.
//  2. The wing: the four corners of the slot (root and tip, leading and trailing edge) coincide
//     with the reference's within `tolerance` and every slot node lies on the planform (between
//     the edges, root to tip, in the plane z = 0), within `tolerance` plus the slot thickness.
#include <string>
#include <vector>

#include "common/geometry/wing_planform.hpp"
#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

/// The default tolerance [root chords] of check_grid_geometry: a tenth of a percent of the root
/// chord, 25 times below the finest chordwise surface spacing of the committed grids (1/40 of the
/// chord near the edges of the coarse grid; 1/60 baseline) so that a grid of another wing cannot
/// pass, and 10^4 times above single-precision rounding so that a grid written in float does.
inline constexpr double kGridGeometryTolerance = 1.0e-3;

/// Throws std::invalid_argument naming the node (i, j, k), its position and what to do when the
/// coordinates `xyz` (3 per node, the layout of StructuredGrid::xyz, [root chords]) do not fit
/// `reference` (the grid generated from the case: sizes, slot) and `planform` [m].
void check_grid_geometry(const StructuredGrid& reference, const std::vector<double>& xyz,
                         const geometry::CroppedDeltaPlanform& planform, double tolerance = kGridGeometryTolerance);

}  // namespace aero::fluid
