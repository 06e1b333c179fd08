// FlowRanks over MPI (flow_ranks.hpp): MPI_COMM_WORLD, one block per rank.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "fluid_node/flow_ranks.hpp"
#include "fluid_node/mpi/mpi_block_exchange.hpp"

namespace aero::fluid {
namespace {

class MpiFlowRanks final : public FlowRanks {
 public:
  explicit MpiFlowRanks(const BlockDecomposition& dec) : ex_(MPI_COMM_WORLD, dec) {}
  ~MpiFlowRanks() override {
    int fin = 0;
    MPI_Finalized(&fin);
    if (!fin) MPI_Finalize();
  }
  [[nodiscard]] int rank() const override { return ex_.rank(); }
  [[nodiscard]] int size() const override { return ex_.size(); }
  void broadcast(std::int64_t* v, int n) override { MPI_Bcast(v, n, MPI_INT64_T, 0, ex_.comm()); }
  void broadcast(std::vector<double>& v) override {
    std::int64_t n = static_cast<std::int64_t>(v.size());
    broadcast(&n, 1);
    v.resize(static_cast<std::size_t>(n));
    MPI_Bcast(v.data(), static_cast<int>(n), MPI_DOUBLE, 0, ex_.comm());
  }
  void broadcast(std::string& s) override {
    std::int64_t n = static_cast<std::int64_t>(s.size());
    broadcast(&n, 1);
    s.resize(static_cast<std::size_t>(n));
    MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, ex_.comm());
  }
  void broadcast_command(std::int64_t* v, int n) override {
    MPI_Request req = MPI_REQUEST_NULL;
    MPI_Ibcast(v, n, MPI_INT64_T, 0, ex_.comm(), &req);
    if (rank() == 0) {
      MPI_Wait(&req, MPI_STATUS_IGNORE);
      return;
    }
    // Polls without sleeping for a short while (a command that follows at once, as the next
    // subiteration after a quick coupler turn), then sleeps between polls, 20 us doubling up to
    // 2 ms: a long wait costs at most 2 ms of delay and almost no processor time.
    int done = 0;
    for (int spin = 0; spin < 1000 && !done; ++spin) MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    std::chrono::microseconds nap(20);
    while (!done) {
      std::this_thread::sleep_for(nap);
      nap = std::min(2 * nap, std::chrono::microseconds(2000));
      MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    }
  }
  [[nodiscard]] const BlockDecomposition& decomposition() const override { return ex_.decomposition(); }
  [[nodiscard]] BlockExchange& exchange() override { return ex_; }
  void gather(const double* block, int ncomp, const IndexBox& region, double* whole) override {
    ex_.gather_owned(block, ncomp, region, whole);
  }
  void scatter(const double* whole, int ncomp, double* block) override { ex_.scatter_extended(whole, ncomp, block); }
  [[noreturn]] void abort(int code) override {
    MPI_Abort(ex_.comm(), code);
    std::abort();
  }

 private:
  MpiBlockExchange ex_;
};

}  // namespace

std::unique_ptr<FlowRanks> start_flow_ranks(const StructuredGrid& grid, const std::string& choice) {
  if (!started_on_several_ranks()) return nullptr;
  int init = 0;
  MPI_Initialized(&init);
  if (!init) MPI_Init(nullptr, nullptr);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  BlockDecomposition dec;
  try {
    dec = decompose(grid, size, parse_decomposition(choice));
  } catch (const std::invalid_argument& e) {
    MPI_Finalize();
    throw std::invalid_argument(std::string("[fluid] decomposition: ") + e.what());
  }
  return std::make_unique<MpiFlowRanks>(dec);
}

}  // namespace aero::fluid
