#pragma once
// What a block of a decomposed grid needs from the other blocks (docs/fluid.md, "Parallel
// (MPI)"): the overlap values from their owners and global sums, maxima and minima. fluid_core
// calls it once per exchange (after the boundary conditions of an update, for the norms of a
// subiteration), never inside a line pass; it knows no MPI. fluid_node/mpi implements it over MPI
// ranks. A solver without one (the whole grid in one block) runs exactly the single-block code.
#include <cstdint>

namespace aero::fluid {

class BlockExchange {
 public:
  virtual ~BlockExchange() = default;
  /// Overwrites the overlap nodes of `field` (ncomp values per node of the extended block, the
  /// solver's node order) with the values of the blocks that own them. Collective.
  virtual void exchange(double* field, int ncomp) = 0;
  /// Element-wise sums / maxima over all blocks, in place. Collective.
  virtual void sum(double* values, int count) = 0;
  virtual void max(double* values, int count) = 0;
  /// The smallest `value` over all blocks and its `index` (the smallest index among equal values).
  /// Collective.
  virtual void min_location(double& value, std::int64_t& index) = 0;
  /// This block's number (the MPI rank) and the block count.
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int size() const = 0;
};

}  // namespace aero::fluid
