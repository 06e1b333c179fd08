#pragma once
// The fluid node's MPI ranks as the coupled mode sees them (docs/fluid.md, "Parallel (MPI)"):
// rank 0 is the node's only DDS participant; it tells the other ranks which command to run and
// gathers what it publishes or writes. Every call is collective over the ranks. Implemented over
// MPI in fluid_node/mpi (fluid_mpi); a node on one process has none (nullptr).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/block_exchange.hpp"

namespace aero::fluid {

class FlowRanks {
 public:
  virtual ~FlowRanks() = default;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int size() const = 0;
  [[nodiscard]] bool root() const { return rank() == 0; }
  /// From rank 0 to all.
  virtual void broadcast(std::int64_t* values, int count) = 0;
  virtual void broadcast(std::vector<double>& values) = 0;  ///< the size too
  virtual void broadcast(std::string& text) = 0;            ///< the size too
  /// From rank 0 to all, for the next command (CoupledFluid::serve): the other ranks may wait
  /// for it as long as the coupler and the structure node take, so they sleep between polls
  /// instead of spinning on a core (which, with more ranks than free cores, takes it from the
  /// processes they wait for). Does not match broadcast(): every rank calls this one for it.
  virtual void broadcast_command(std::int64_t* values, int count) = 0;
  [[nodiscard]] virtual const BlockDecomposition& decomposition() const = 0;
  /// The exchange of this rank's block (EulerSolver::set_block).
  [[nodiscard]] virtual BlockExchange& exchange() = 0;
  /// Rank 0 gets, in the whole-grid array `whole` (ncomp per node of the whole grid; read and
  /// written on rank 0 only), the values of the nodes of `region` (whole-grid indices) from the
  /// blocks that own them; `block` holds ncomp values per node of this rank's extended box.
  virtual void gather(const double* block, int ncomp, const IndexBox& region, double* whole) = 0;
  /// Every rank gets its extended box of `whole` (read on rank 0 only).
  virtual void scatter(const double* whole, int ncomp, double* block) = 0;
  /// Ends every rank of the node with `code` (MPI_Abort).
  [[noreturn]] virtual void abort(int code) = 0;
};

/// Whether this process was started by mpirun with more than one rank (Open MPI's environment).
[[nodiscard]] bool started_on_several_ranks();

/// MPI_Init and the decomposition of `grid` over the ranks (`choice`: [fluid] decomposition,
/// "auto" or "PxQxR"), when started on several ranks; nullptr otherwise. Throws Failure (usage)
/// when started on several ranks by a fluid_node built without MPI, std::invalid_argument for a
/// decomposition that does not fit.
[[nodiscard]] std::unique_ptr<FlowRanks> start_flow_ranks(const StructuredGrid& grid, const std::string& choice);

}  // namespace aero::fluid
