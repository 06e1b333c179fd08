#include "fluid_node/mpi/mpi_block_exchange.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "fluid_node/core/conserved.hpp"

namespace aero::fluid {
namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

MpiBlockExchange::MpiBlockExchange(MPI_Comm comm, const BlockDecomposition& dec) : dec_(dec) {
  check(MPI_Comm_dup(comm, &comm_), "MPI_Comm_dup");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  if (size_ != dec.blocks())
    throw std::invalid_argument("MPI block exchange: " + std::to_string(size_) + " ranks for " + std::to_string(dec.blocks()) +
                                " blocks");
  ext_ = dec.extended(rank_);
  const IndexBox own = dec.owned(rank_);
  for (int s = 0; s < size_; ++s) {
    if (s == rank_) continue;
    const IndexBox in = intersect(ext_, dec.owned(s));     // what s owns of my overlap
    const IndexBox out = intersect(dec.extended(s), own);  // what I own of s's overlap
    if (!in.empty()) recv_.push_back({s, in, std::vector<double>(kNumCons * in.points())});
    if (!out.empty()) send_.push_back({s, out, std::vector<double>(kNumCons * out.points())});
  }
  requests_.resize(send_.size() + recv_.size());
}

MpiBlockExchange::~MpiBlockExchange() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

void MpiBlockExchange::pack(const Transfer& t, const double* field, int ncomp, double* out) const {
  const std::size_t nc = static_cast<std::size_t>(ncomp), w = nc * static_cast<std::size_t>(t.box.size(0));
  const int e0 = ext_.size(0), e1 = ext_.size(1);
  for (int k = t.box.lo[2]; k <= t.box.hi[2]; ++k)
    for (int j = t.box.lo[1]; j <= t.box.hi[1]; ++j, out += w) {
      const std::size_t q = static_cast<std::size_t>(t.box.lo[0] - ext_.lo[0]) +
                            static_cast<std::size_t>(e0) * (static_cast<std::size_t>(j - ext_.lo[1]) + static_cast<std::size_t>(e1) * static_cast<std::size_t>(k - ext_.lo[2]));
      std::copy(field + nc * q, field + nc * q + w, out);
    }
}

void MpiBlockExchange::unpack(const Transfer& t, const double* in, int ncomp, double* field) const {
  const std::size_t nc = static_cast<std::size_t>(ncomp), w = nc * static_cast<std::size_t>(t.box.size(0));
  const int e0 = ext_.size(0), e1 = ext_.size(1);
  for (int k = t.box.lo[2]; k <= t.box.hi[2]; ++k)
    for (int j = t.box.lo[1]; j <= t.box.hi[1]; ++j, in += w) {
      const std::size_t q = static_cast<std::size_t>(t.box.lo[0] - ext_.lo[0]) +
                            static_cast<std::size_t>(e0) * (static_cast<std::size_t>(j - ext_.lo[1]) + static_cast<std::size_t>(e1) * static_cast<std::size_t>(k - ext_.lo[2]));
      std::copy(in, in + w, field + nc * q);
    }
}

void MpiBlockExchange::exchange(double* field, int ncomp) {
  if (ncomp < 1 || ncomp > kNumCons) throw std::invalid_argument("MPI block exchange: 1 to 5 values per node");
  constexpr int kTag = 15;
  std::size_t r = 0;
  for (auto& t : recv_)
    check(MPI_Irecv(t.buf.data(), static_cast<int>(t.box.points()) * ncomp, MPI_DOUBLE, t.peer, kTag, comm_, &requests_[r++]),
          "MPI_Irecv");
  for (auto& t : send_) {
    pack(t, field, ncomp, t.buf.data());
    const int n = static_cast<int>(t.box.points()) * ncomp;
    check(MPI_Isend(t.buf.data(), n, MPI_DOUBLE, t.peer, kTag, comm_, &requests_[r++]), "MPI_Isend");
    ++counters_.messages;
    counters_.bytes += static_cast<std::int64_t>(n) * 8;
  }
  // Unpack each receive as it completes.
  for (std::size_t done = 0; done < recv_.size(); ++done) {
    int idx = 0;
    check(MPI_Waitany(static_cast<int>(recv_.size()), requests_.data(), &idx, MPI_STATUS_IGNORE), "MPI_Waitany");
    unpack(recv_[static_cast<std::size_t>(idx)], recv_[static_cast<std::size_t>(idx)].buf.data(), ncomp, field);
  }
  check(MPI_Waitall(static_cast<int>(send_.size()), requests_.data() + recv_.size(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  ++counters_.exchanges;
}

void MpiBlockExchange::sum(double* v, int n) {
  check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_), "MPI_Allreduce");
  ++counters_.reductions;
}

void MpiBlockExchange::max(double* v, int n) {
  check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
  ++counters_.reductions;
}

void MpiBlockExchange::min_location(double& value, std::int64_t& index) {
  double mine[2] = {value, static_cast<double>(index)};
  std::vector<double> all(2 * static_cast<std::size_t>(size_));
  check(MPI_Allgather(mine, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, comm_), "MPI_Allgather");
  ++counters_.reductions;
  for (int s = 0; s < size_; ++s) {
    const double v = all[2 * static_cast<std::size_t>(s)], i = all[2 * static_cast<std::size_t>(s) + 1];
    if (v < value || (v == value && i < static_cast<double>(index))) {
      value = v;
      index = static_cast<std::int64_t>(i);
    }
  }
}

void MpiBlockExchange::gather_owned(const double* block, int ncomp, std::vector<double>& whole) const {
  if (rank_ == 0) whole.assign(static_cast<std::size_t>(ncomp) * static_cast<std::size_t>(dec_.n[0]) * dec_.n[1] * dec_.n[2], 0.0);
  gather_owned(block, ncomp, IndexBox{{0, 0, 0}, {dec_.n[0] - 1, dec_.n[1] - 1, dec_.n[2] - 1}}, whole.data());
}

void MpiBlockExchange::gather_owned(const double* block, int ncomp, const IndexBox& region, double* whole) const {
  // Each rank packs the part of `region` it owns; rank 0 receives them in rank order and places them.
  const IndexBox mine = intersect(dec_.owned(rank_), region);
  if (rank_ != 0) {
    if (mine.empty()) return;
    std::vector<double> buf(static_cast<std::size_t>(ncomp) * mine.points());
    pack(Transfer{rank_, mine, {}}, block, ncomp, buf.data());
    check(MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, 16, comm_), "MPI_Send");
    return;
  }
  std::vector<double> in;
  for (int s = 0; s < size_; ++s) {
    const IndexBox o = intersect(dec_.owned(s), region);
    if (o.empty()) continue;
    in.resize(static_cast<std::size_t>(ncomp) * o.points());
    if (s == 0)
      pack(Transfer{0, o, {}}, block, ncomp, in.data());
    else
      check(MPI_Recv(in.data(), static_cast<int>(in.size()), MPI_DOUBLE, s, 16, comm_, MPI_STATUS_IGNORE), "MPI_Recv");
    copy_block_to_box(o, in.data(), o, dec_.n, ncomp, whole);
  }
}

void MpiBlockExchange::scatter_extended(const double* whole, int ncomp, double* block) const {
  if (rank_ == 0) {
    for (int s = 1; s < size_; ++s) {
      const IndexBox e = dec_.extended(s);
      std::vector<double> out(static_cast<std::size_t>(ncomp) * e.points());
      copy_box_to_block(dec_.n, whole, e, ncomp, out.data());
      check(MPI_Send(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, s, 17, comm_), "MPI_Send");
    }
    copy_box_to_block(dec_.n, whole, ext_, ncomp, block);
    return;
  }
  check(MPI_Recv(block, static_cast<int>(static_cast<std::size_t>(ncomp) * ext_.points()), MPI_DOUBLE, 0, 17, comm_, MPI_STATUS_IGNORE),
        "MPI_Recv");
}

}  // namespace aero::fluid
