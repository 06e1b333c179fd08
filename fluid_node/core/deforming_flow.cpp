#include "fluid_node/core/deforming_flow.hpp"

#include "common/error/assert.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace aero::fluid {

DeformingGridFlow::DeformingGridFlow(EulerSolver solver, AlgebraicGridMotion motion, double dt)
    : solver_(std::move(solver)), motion_(std::move(motion)), dt_(dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("deforming flow: the physical time step must be positive");
  xn_ = solver_.grid().xyz;
  xnm1_ = xn_;
  gv_.assign(xn_.size(), 0.0);
  jinv_n_.assign(solver_.grid().points(), 0.0);
  for (std::size_t p = 0; p < jinv_n_.size(); ++p) jinv_n_[p] = solver_.metrics().at(p)[kJinv];
  jinv_nm1_ = jinv_n_;
}

DeformingGridFlow::DeformingGridFlow(EulerSolver solver, AlgebraicGridMotion motion, double dt, const IndexBox& box)
    : DeformingGridFlow(std::move(solver), std::move(motion), dt) {
  const StructuredGrid& g = solver_.grid();
  if (box.size(0) != g.n[0] || box.size(1) != g.n[1] || box.size(2) != g.n[2] || !solver_.block_exchange())
    throw std::invalid_argument("deforming flow: the block's box does not match its solver, or set_block() was not called");
  box_ = box;
  whole_.n = motion_.grid_size();
  whole_.xyz = motion_.reference_coordinates();
}

void DeformingGridFlow::begin_step() {
  solver_.begin_step();
  moved_ = false;
}

DeformationCheck DeformingGridFlow::move_grid(const std::vector<double>& d) {
  StructuredGrid& g = solver_.mutable_grid();
  DeformationCheck chk = motion_.deform_unchecked(d, box_ ? whole_ : g);
  if (box_) copy_box_to_block(whole_.n, whole_.xyz.data(), *box_, 3, g.xyz.data());
  // x_t^{n+1} with the phi of Eq. 3 (backward Euler on the first step after a start).
  const double phi = solver_.has_previous_level() ? solver_.parameters().phi : 0.0;
  const double a = (1.0 + phi) / dt_, b = -(1.0 + 2.0 * phi) / dt_, c = phi / dt_;
  const std::size_t n = gv_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q) gv_[q] = a * g.xyz[q] + b * xn_[q] + c * xnm1_[q];
  if (box_) {
    block_metrics(chk);
    solver_.apply_boundary_conditions();
    moved_ = true;
    return chk;
  }
  try {
    solver_.update_metrics(gv_);
  } catch (const std::runtime_error&) {
    // A non-positive 1/J: the deformation check names the node and the displacement.
    try {
      motion_.check(g);
    } catch (...) {
      std::copy(xn_.begin(), xn_.end(), g.xyz.begin());
      throw;
    }
    std::copy(xn_.begin(), xn_.end(), g.xyz.begin());
    throw;
  }
  // Smallest volume and volume ratio from the metric update's 1/J (the same differences).
  const auto& v0 = motion_.reference_volumes();
  const std::size_t np = v0.size();
  double vmin = 1e300, rmin = 1e300;
  std::size_t at = 0;
  for (std::size_t p = 0; p < np; ++p) {
    const double v = solver_.metrics().at(p)[kJinv], r = v / v0[p];
    vmin = std::min(vmin, v);
    if (r < rmin) {
      rmin = r;
      at = p;
    }
  }
  chk.min_jinv = vmin;
  chk.min_jinv_ratio = rmin;
  chk.at = {static_cast<int>(at % static_cast<std::size_t>(g.n[0])), static_cast<int>((at / static_cast<std::size_t>(g.n[0])) % static_cast<std::size_t>(g.n[1])),
            static_cast<int>(at / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1])))};
  // The boundary values of the iterate belong to the new grid at once (moving slip walls take
  // the new wall speed; far field, symmetry relative to the new faces).
  solver_.apply_boundary_conditions();
  moved_ = true;
  return chk;
}

void DeformingGridFlow::block_metrics(DeformationCheck& chk) {
  BlockExchange& ex = *solver_.block_exchange();
  StructuredGrid& g = solver_.mutable_grid();
  // A fold anywhere stops every block with the same message: each holds the whole deformed grid.
  std::string failure;
  try {
    solver_.update_metrics(gv_);
  } catch (const std::runtime_error& e) {
    failure = e.what();
  }
  double failed = failure.empty() ? 0.0 : 1.0;
  ex.max(&failed, 1);
  if (failed > 0.0) {
    std::copy(xn_.begin(), xn_.end(), g.xyz.begin());
    motion_.check(whole_);  // throws GridFoldError naming the node
    throw std::runtime_error(failure.empty() ? "fluid: the metric update failed on another rank" : failure + " (rank " + std::to_string(ex.rank()) + ")");
  }
  // Smallest volume and volume ratio over the owned nodes of all blocks.
  const auto& v0 = motion_.reference_volumes();
  const BlockPlacement& pl = solver_.placement();
  const IndexBox& o = pl.owned;
  const double* jinv = solver_.metrics().component(kJinv);
  double vmin = 1e300, rmin = 1e300;
  std::int64_t at = 0;
  for (int k = o.lo[2]; k <= o.hi[2]; ++k)
    for (int j = o.lo[1]; j <= o.hi[1]; ++j)
      for (int i = o.lo[0]; i <= o.hi[0]; ++i) {
        const std::int64_t q = (i + pl.offset[0]) + static_cast<std::int64_t>(whole_.n[0]) * ((j + pl.offset[1]) + static_cast<std::int64_t>(whole_.n[1]) * (k + pl.offset[2]));
        const double v = jinv[g.index(i, j, k)], r = v / v0[static_cast<std::size_t>(q)];
        vmin = std::min(vmin, v);
        if (r < rmin) {
          rmin = r;
          at = q;
        }
      }
  double neg = -vmin;
  ex.max(&neg, 1);
  ex.min_location(rmin, at);
  chk.min_jinv = -neg;
  chk.min_jinv_ratio = rmin;
  chk.at = {static_cast<int>(at % whole_.n[0]), static_cast<int>((at / whole_.n[0]) % whole_.n[1]),
            static_cast<int>(at / (static_cast<std::int64_t>(whole_.n[0]) * whole_.n[1]))};
}

double DeformingGridFlow::subiteration(double dtau) {
  if (!moved_) throw std::logic_error("deforming flow: call move_grid() after begin_step() and before subiteration()");
  return solver_.subiteration(dt_, dtau);
}

void DeformingGridFlow::commit() {
  if (!moved_) throw std::logic_error("deforming flow: commit() without move_grid() in this step");
  solver_.commit();
  std::swap(xnm1_, xn_);
  std::copy(solver_.grid().xyz.begin(), solver_.grid().xyz.end(), xn_.begin());
  std::swap(jinv_nm1_, jinv_n_);
  for (std::size_t p = 0; p < jinv_n_.size(); ++p) {
    jinv_n_[p] = solver_.metrics().at(p)[kJinv];
    // Invariants of a committed level (Debug builds): positive cell volume, density, pressure.
    AERO_ASSERT(jinv_n_[p] > 0.0, "committed cell volume 1/J = " << jinv_n_[p] << " at node " << p);
    AERO_ASSERT(solver_.state()[kNumCons * p + kRho] > 0.0 &&
                    pressure(solver_.state().data() + kNumCons * p, solver_.parameters().gamma) > 0.0,
                "committed density or pressure not positive at node " << p);
  }
  time_ += dt_;
  ++step_;
  moved_ = false;
}

CommittedState DeformingGridFlow::committed() const {
  return {solver_.level_n(), solver_.level_nm1(), xn_, xnm1_, solver_.has_previous_level(), step_, time_, dt_};
}

void DeformingGridFlow::restore(const CommittedState& s) {
  if (s.xn.size() != xn_.size() || s.xnm1.size() != xnm1_.size())
    throw std::invalid_argument("deforming flow: restored coordinates do not match the grid");
  solver_.restore_levels(s.un, s.unm1, s.have_previous);
  xn_ = s.xn;
  xnm1_ = s.xnm1;
  step_ = s.step;
  time_ = s.time;
  dt_ = s.dt;
  // Metrics of x^n for the volumes at n; those at n-1 from x^{n-1} (both without time terms).
  StructuredGrid& g = solver_.mutable_grid();
  std::copy(xnm1_.begin(), xnm1_.end(), g.xyz.begin());
  solver_.update_metrics();
  for (std::size_t p = 0; p < jinv_nm1_.size(); ++p) jinv_nm1_[p] = solver_.metrics().at(p)[kJinv];
  std::copy(xn_.begin(), xn_.end(), g.xyz.begin());
  solver_.update_metrics();
  for (std::size_t p = 0; p < jinv_n_.size(); ++p) jinv_n_[p] = solver_.metrics().at(p)[kJinv];
  moved_ = false;
}

}  // namespace aero::fluid
