#pragma once
// Decomposition of the structured grid into overlapping blocks, one per MPI rank (docs/fluid.md,
// "Parallel (MPI)"). Pure index arithmetic: no MPI here.
//
// The grid is cut by planes of constant index into counts[0] x counts[1] x counts[2] blocks. A
// block OWNS the nodes between its cuts; its EXTENDED box adds `overlap` ghost layers of the
// neighbours' nodes on every cut side. Each rank runs the unchanged single-block solver on its
// extended box, whose cut faces are interface faces (StructuredGrid::interface); every node it
// does not own is a boundary node of its implicit operator (Delta U = 0, EulerSolver::set_block)
// and takes its value from the owning block after every update, i.e. the owned lines' implicit
// solves end at the block boundary with the neighbours' values lagged by one subiteration as
// boundary data, the lagged-interface approach of the FDL3DI codes (Gordnier & Visbal; Morton,
// Rizzetta & Melville). With 2 layers (the least, kMinBlockOverlap) every owned node's
// right-hand side reads only nodes whose values and metrics are those of the whole grid: the
// flux difference and the JST dissipation (Jameson, Schmidt & Turkel 1981: fourth difference and
// pressure sensor) reach 2 nodes, the metrics and the GCL term of a neighbour 1 node, and those
// metrics (Thomas & Lombard products of central differences) read the coordinates 1 node further,
// so converged subiterations solve exactly the single-block equations.
//
// Cut positions are restricted so that the boundary conditions stay block-local: a cut keeps the
// first three nodes off a face inside one block (a boundary node reads two nodes inward), and a
// zeta cut keeps the wing slot's two planes and the nodes above and below them (the slot walls'
// interior neighbours) inside every extended box that touches them. Periodic directions are not
// cut.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

/// Overlap layers of an extended block beyond each cut [nodes]: the default, and the range
/// decompose() accepts (fewer than 2 layers would change the owned nodes' right-hand side).
constexpr int kBlockOverlap = 2;
constexpr int kMinBlockOverlap = 2;
constexpr int kMaxBlockOverlap = 3;

/// A box of node indices, lo..hi inclusive in each direction.
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{-1, -1, -1};
  [[nodiscard]] int size(int d) const { return hi[static_cast<std::size_t>(d)] - lo[static_cast<std::size_t>(d)] + 1; }
  [[nodiscard]] std::size_t points() const;
  [[nodiscard]] bool empty() const { return size(0) <= 0 || size(1) <= 0 || size(2) <= 0; }
  [[nodiscard]] bool contains(int i, int j, int k) const {
    return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
  }
};
[[nodiscard]] IndexBox intersect(const IndexBox& a, const IndexBox& b);

struct BlockDecomposition {
  std::array<int, 3> n{0, 0, 0};         ///< global grid size
  std::array<std::vector<int>, 3> cuts;  ///< per direction: first index of blocks 1..counts-1 (sorted)
  bool automatic = true;                 ///< chosen by decompose(), not given by the user
  int overlap = kBlockOverlap;           ///< layers of the extended box beyond each cut [nodes]

  [[nodiscard]] std::array<int, 3> counts() const {
    return {static_cast<int>(cuts[0].size()) + 1, static_cast<int>(cuts[1].size()) + 1, static_cast<int>(cuts[2].size()) + 1};
  }
  [[nodiscard]] int blocks() const;
  /// Block b = b0 + c0 (b1 + c1 b2) (i fastest, as the nodes).
  [[nodiscard]] std::array<int, 3> block_position(int b) const;
  [[nodiscard]] IndexBox owned(int b) const;
  /// owned(b) grown by `overlap` layers on every side that is a cut (clipped to the grid).
  [[nodiscard]] IndexBox extended(int b) const;
  /// The line-pass work of block b [nodes]: the solver's line passes (flux differences and
  /// implicit factors) run only along the lines through its owned nodes (EulerSolver::set_block),
  /// each over its extended length, so a direction-d pass covers ext_d x owned_e x owned_f nodes;
  /// the mean over the three directions.
  [[nodiscard]] double line_work(int b) const;
  /// The nodes block b writes in the flow output (a .vts piece of the .pvts): its owned nodes
  /// and, on its high side of every cut, the first layer of the next block's nodes (the face that
  /// adjacent structured pieces share), so the pieces' cells cover the grid once.
  [[nodiscard]] IndexBox output_piece(int b) const;
  /// The rank that owns global node (i, j, k).
  [[nodiscard]] int owner(int i, int j, int k) const;
  /// Largest extended block over the mean owned block [-] (what the automatic choice balances).
  [[nodiscard]] double imbalance() const;
  /// Largest line_work() over the mean owned block [-]: the slowest rank's work, redundant overlap
  /// work included, over the ideal.
  [[nodiscard]] double work_imbalance() const;
  /// Nodes every rank receives in one exchange, summed over the ranks (sum of extended minus owned).
  [[nodiscard]] std::size_t halo_points() const;
  /// "1x2x1 (automatic): 2 blocks; i 0-40 | j 0-15, 16-30 | k 0-44; largest block 1.02 x mean".
  [[nodiscard]] std::string describe() const;
};

/// The decomposition of `g` into `ranks` blocks. counts = {0, 0, 0}: automatic (over every
/// factorisation of `ranks` and allowed cut positions: the smallest line-pass work of the largest
/// block, owned lengths plus a third of the overlap on each cut side per direction, with
/// a 3 % penalty per cut through the wing planform, where the slot's own lines are cut, and 50 %
/// per zeta cut, which lags the stiffest implicit factor and slows the subiterations most).
/// Otherwise the given block counts per direction (their product must be `ranks`). `overlap`:
/// layers beyond each cut, kMinBlockOverlap..kMaxBlockOverlap. Throws std::invalid_argument
/// naming the reason when no valid decomposition exists (too many ranks for the grid, a periodic
/// direction cut, blocks too thin, an overlap out of range).
[[nodiscard]] BlockDecomposition decompose(const StructuredGrid& g, int ranks, std::array<int, 3> counts = {0, 0, 0},
                                           int overlap = kBlockOverlap);

/// Parses a decomposition choice: "auto" -> {0, 0, 0}, "PxQxR" -> {P, Q, R}; throws
/// std::invalid_argument otherwise.
[[nodiscard]] std::array<int, 3> parse_decomposition(const std::string& s);

/// The grid of an extended block: the coordinates of `box`, the face patches clipped to it (only
/// on the faces that are faces of the whole grid), the slot clipped to it, and the cut faces
/// marked as interface faces.
[[nodiscard]] StructuredGrid block_grid(const StructuredGrid& global, const IndexBox& box);

/// Where a block lies in the whole grid: what the solver needs to count each node once and to
/// name nodes by their global index.
struct BlockPlacement {
  std::array<int, 3> offset{0, 0, 0};    ///< global index of the block's node (0, 0, 0)
  std::array<int, 3> global_n{0, 0, 0};  ///< size of the whole grid
  IndexBox owned;                        ///< the owned nodes, in block (local) indices
  int rank = 0;
};
[[nodiscard]] BlockPlacement block_placement(const BlockDecomposition& dec, int b);

/// Copies the nodes of `box` (ncomp values per node) from a whole-grid array into a block array
/// laid out over `box`, and back (only the nodes of `sub` inside the block).
void copy_box_to_block(const std::array<int, 3>& global_n, const double* global, const IndexBox& box, int ncomp, double* block);
void copy_block_to_box(const IndexBox& box, const double* block, const IndexBox& sub, const std::array<int, 3>& global_n,
                       int ncomp, double* global);

}  // namespace aero::fluid
