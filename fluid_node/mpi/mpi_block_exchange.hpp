#pragma once
// BlockExchange over MPI ranks (docs/fluid.md, "Parallel (MPI)"): rank r runs block r of a
// BlockDecomposition. An exchange posts one non-blocking receive and one send per neighbouring
// block (faces, edges and corners: every block whose owned box meets this block's extended box),
// packs and unpacks the boxes, and waits; the reductions are MPI_Allreduce. Counts messages and
// bytes for the communication figures of the benchmark. Buffers are allocated in the constructor.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/block_exchange.hpp"

namespace aero::fluid {

/// Messages and bytes this rank sent since the last reset.
struct ExchangeCounters {
  std::int64_t exchanges = 0;   ///< exchange() calls
  std::int64_t messages = 0;    ///< point-to-point messages sent
  std::int64_t bytes = 0;       ///< bytes sent in them
  std::int64_t reductions = 0;  ///< Allreduce calls
};

class MpiBlockExchange final : public BlockExchange {
 public:
  /// `comm` must have dec.blocks() ranks; this rank runs block `rank(comm)`. The communicator is
  /// duplicated (the exchange's messages cannot match anyone else's).
  MpiBlockExchange(MPI_Comm comm, const BlockDecomposition& dec);
  ~MpiBlockExchange() override;
  MpiBlockExchange(const MpiBlockExchange&) = delete;
  MpiBlockExchange& operator=(const MpiBlockExchange&) = delete;

  void exchange(double* field, int ncomp) override;
  void sum(double* values, int count) override;
  void max(double* values, int count) override;
  void min_location(double& value, std::int64_t& index) override;
  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }

  [[nodiscard]] MPI_Comm comm() const { return comm_; }
  [[nodiscard]] const BlockDecomposition& decomposition() const { return dec_; }
  [[nodiscard]] const ExchangeCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }
  /// Number of neighbouring blocks this rank exchanges with.
  [[nodiscard]] int neighbours() const { return static_cast<int>(recv_.size()); }

  /// Rank 0 gets the whole-grid array (ncomp per node) assembled from every block's owned nodes
  /// (`block`: over the extended box); `whole` is resized on rank 0 and untouched elsewhere.
  void gather_owned(const double* block, int ncomp, std::vector<double>& whole) const;
  /// The same for the nodes of `region` (whole-grid indices) only, into rank 0's whole-grid array
  /// `whole` (ncomp per node of the whole grid; other nodes untouched; unused elsewhere).
  void gather_owned(const double* block, int ncomp, const IndexBox& region, double* whole) const;
  /// Every rank gets its extended box of the whole-grid array held by rank 0 (`whole` is read on
  /// rank 0 only; `block` must hold ncomp values per node of the extended box).
  void scatter_extended(const double* whole, int ncomp, double* block) const;

 private:
  struct Transfer {
    int peer = 0;
    IndexBox box;             ///< in global indices
    std::vector<double> buf;  ///< kNumCons values per node at most
  };
  void pack(const Transfer& t, const double* field, int ncomp, double* out) const;
  void unpack(const Transfer& t, const double* in, int ncomp, double* field) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  BlockDecomposition dec_;
  IndexBox ext_;
  std::vector<Transfer> send_, recv_;
  std::vector<MPI_Request> requests_;
  ExchangeCounters counters_;
};

}  // namespace aero::fluid
