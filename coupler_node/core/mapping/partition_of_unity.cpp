#include "coupler_node/core/mapping/partition_of_unity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupler_node/core/mapping/point_buckets.hpp"
#include "coupler_node/core/mapping/thin_plate_spline.hpp"

namespace aero::coupler {
namespace {

/// delta / H: the patch radius over the largest distance of a source point from its patch
/// centre, so every source point has a patch weight psi(r <= 2/3) > 0 (header).
constexpr double kPatchOverlap = 1.5;

PointMatrix lift(const Eigen::MatrixX2d& p) {  // (xi, eta, 0) for PointBuckets
  PointMatrix q(p.rows(), 3);
  q.leftCols<2>() = p;
  q.col(2).setZero();
  return q;
}

/// Mean distance of a point to its nearest other point (n >= 2): buckets of a radius doubled
/// until every point has found its neighbour.
double mean_nearest_neighbour_distance(const PointMatrix& p) {
  const Eigen::Index n = p.rows();
  const Eigen::Vector3d extent = p.colwise().maxCoeff() - p.colwise().minCoeff();
  double radius = 2.0 * std::sqrt(std::max(extent.x() * extent.y(), 1e-300) / static_cast<double>(n));
  radius = std::max(radius, extent.maxCoeff() / static_cast<double>(n));
  std::vector<double> nearest(static_cast<std::size_t>(n), -1.0);
  std::vector<int> pending(static_cast<std::size_t>(n)), near, still;
  for (Eigen::Index i = 0; i < n; ++i) pending[static_cast<std::size_t>(i)] = static_cast<int>(i);
  while (!pending.empty()) {
    const PointBuckets buckets(p, radius);
    still.clear();
    for (int i : pending) {
      buckets.all_within(p.row(i).transpose(), near);
      double best = std::numeric_limits<double>::infinity();
      for (int j : near) {
        if (j != i) best = std::min(best, (p.row(i) - p.row(j)).norm());
      }
      if (std::isfinite(best)) nearest[static_cast<std::size_t>(i)] = best;
      else still.push_back(i);
    }
    pending.swap(still);
    radius *= 2.0;
  }
  double sum = 0.0;
  for (double d : nearest) sum += d;
  return sum / static_cast<double>(n);
}

struct Patch {
  int centre = 0;            ///< index of the source point at its centre
  double radius = 0.0;       ///< delta_p [-]
  std::vector<int> sources;  ///< source points inside, ascending
  std::vector<int> targets;  ///< target points inside
  std::vector<double> psi;   ///< psi(|y_t - c_p| / delta_p) of those targets
};

/// Indices (ascending) of the k points of p nearest to q, and the radius that just holds them.
std::vector<int> nearest_points(const PointMatrix& p, const Eigen::Vector3d& q, int k, double& radius) {
  std::vector<std::pair<double, int>> d(static_cast<std::size_t>(p.rows()));
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    d[static_cast<std::size_t>(i)] = {(p.row(i).transpose() - q).norm(), static_cast<int>(i)};
  }
  std::nth_element(d.begin(), d.begin() + (k - 1), d.end());
  // A little beyond the k-th distance, so the k-th point has a (small) positive weight.
  radius = d[static_cast<std::size_t>(k - 1)].first * (1.0 + 1e-6);
  std::vector<int> out;
  for (const auto& [dist, i] : d) {
    if (dist <= radius) out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

PartitionOfUnityInterpolation::PartitionOfUnityInterpolation(const Eigen::MatrixX2d& sources,
                                                             const Eigen::MatrixX2d& targets,
                                                             const PartitionOfUnityOptions& options) {
  const Eigen::Index n = sources.rows(), m = targets.rows();
  if (n < 3) {
    throw std::invalid_argument("partition-of-unity mapping: " + std::to_string(n) +
                                " source point(s); at least 3 non-collinear points are needed");
  }
  if (!sources.allFinite() || !targets.allFinite()) {
    throw std::invalid_argument("partition-of-unity mapping: a point coordinate is NaN or infinite");
  }
  if (options.min_points_per_patch < 3 || options.points_per_patch < options.min_points_per_patch) {
    throw std::invalid_argument("partition-of-unity mapping: points_per_patch (" +
                                std::to_string(options.points_per_patch) + ") and min_points_per_patch (" +
                                std::to_string(options.min_points_per_patch) +
                                ") must satisfy 3 <= min_points_per_patch <= points_per_patch");
  }
  check_distinct_in_plane(sources, 1e-8);
  const int np = static_cast<int>(std::min<Eigen::Index>(options.points_per_patch, n));
  const int nmin = static_cast<int>(std::min<Eigen::Index>(options.min_points_per_patch, n));

  const PointMatrix src = lift(sources), tgt = lift(targets);
  const double hbar = mean_nearest_neighbour_distance(src);
  const double delta = hbar * std::sqrt(np / std::numbers::pi);
  const double spacing = delta / kPatchOverlap;

  // Patch centres: a greedy cover of the source points by discs of radius `spacing`.
  std::vector<int> centres;
  {
    const PointBuckets near_spacing(src, spacing);
    std::vector<char> covered(static_cast<std::size_t>(n), 0);
    std::vector<int> near;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (covered[static_cast<std::size_t>(i)]) continue;
      centres.push_back(static_cast<int>(i));
      near_spacing.all_within(src.row(i).transpose(), near);
      for (int j : near) covered[static_cast<std::size_t>(j)] = 1;
    }
  }

  // The patches' source and target points, and the Shepard denominators sum_q psi_q(y_t).
  const PointBuckets source_buckets(src, delta), target_buckets(tgt, delta);
  std::vector<Patch> patches(centres.size());
  std::vector<double> psi_sum(static_cast<std::size_t>(m), 0.0);
  std::vector<int> near;
  for (std::size_t p = 0; p < centres.size(); ++p) {
    Patch& patch = patches[p];
    patch.centre = centres[p];
    patch.radius = delta;
    const Eigen::Vector3d c = src.row(patch.centre).transpose();
    source_buckets.all_within(c, patch.sources);
    const bool enlarged = static_cast<int>(patch.sources.size()) < nmin;
    if (enlarged) {
      patch.sources = nearest_points(src, c, nmin, patch.radius);
      ++stats_.enlarged_patches;
    }
    if (enlarged) {  // beyond the buckets' radius: every target point is a candidate
      near.clear();
      for (Eigen::Index t = 0; t < m; ++t) {
        if ((tgt.row(t).transpose() - c).norm() < patch.radius) near.push_back(static_cast<int>(t));
      }
    } else {
      target_buckets.all_within(c, near);
    }
    for (int t : near) {
      const double w = wendland_c2((tgt.row(t).transpose() - c).norm() / patch.radius);
      if (w <= 0.0) continue;
      patch.targets.push_back(t);
      patch.psi.push_back(w);
      psi_sum[static_cast<std::size_t>(t)] += w;
    }
  }
  for (Eigen::Index t = 0; t < m; ++t) {
    if (psi_sum[static_cast<std::size_t>(t)] > 0.0) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) nearest = std::min(nearest, (tgt.row(t) - src.row(i)).norm());
    std::ostringstream msg;
    msg << "partition-of-unity mapping: target point " << t << " at in-plane (" << targets(t, 0) << ", "
        << targets(t, 1) << ") lies in no patch: it is " << nearest
        << " (in units of the source surface's in-plane radius) from the nearest source point, "
           "beyond the patch radius "
        << delta << "; the two interface meshes must cover the same surface";
    throw std::invalid_argument(msg.str());
  }

  // Each patch's local TPS and its rows of H: H(t, j) += w_p(y_t) [H_p]_(t, j).
  std::vector<std::vector<Eigen::Triplet<double>>> entries(patches.size());
  std::vector<std::string> failures(patches.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const Patch& patch = patches[p];
    if (patch.targets.empty()) continue;
    const Eigen::RowVector2d c = sources.row(patch.centre);
    Eigen::MatrixX2d local_sources(static_cast<Eigen::Index>(patch.sources.size()), 2);
    for (std::size_t j = 0; j < patch.sources.size(); ++j) {
      local_sources.row(static_cast<Eigen::Index>(j)) = (sources.row(patch.sources[j]) - c) / patch.radius;
    }
    Eigen::MatrixX2d local_targets(static_cast<Eigen::Index>(patch.targets.size()), 2);
    for (std::size_t t = 0; t < patch.targets.size(); ++t) {
      local_targets.row(static_cast<Eigen::Index>(t)) = (targets.row(patch.targets[t]) - c) / patch.radius;
    }
    try {
      const ThinPlateSpline tps(local_sources);
      const Eigen::MatrixXd ht = tps.interpolation_matrix_transpose(local_targets);  // n_p x m_p
      auto& out = entries[p];
      out.reserve(patch.sources.size() * patch.targets.size());
      for (std::size_t t = 0; t < patch.targets.size(); ++t) {
        const int target = patch.targets[t];
        const double w = patch.psi[t] / psi_sum[static_cast<std::size_t>(target)];
        for (std::size_t j = 0; j < patch.sources.size(); ++j) {
          out.emplace_back(target, patch.sources[j], w * ht(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(t)));
        }
      }
    } catch (const std::invalid_argument& e) {
      failures[p] = e.what();
    }
  }
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (failures[p].empty()) continue;
    std::ostringstream msg;
    msg << "partition-of-unity mapping: the local thin-plate spline of the patch around source point "
        << patches[p].centre << " (" << patches[p].sources.size() << " source points within "
        << patches[p].radius << ") failed: " << failures[p]
        << "; a patch needs source points that are not collinear (raise the points per patch)";
    throw std::invalid_argument(msg.str());
  }

  std::size_t count = 0;
  for (const auto& e : entries) count += e.size();
  std::vector<Eigen::Triplet<double>> all;
  all.reserve(count);
  for (auto& e : entries) {
    all.insert(all.end(), e.begin(), e.end());
    std::vector<Eigen::Triplet<double>>().swap(e);
  }
  h_.resize(m, n);
  h_.setFromTriplets(all.begin(), all.end());  // duplicates (shared sources of patches) summed
  h_.makeCompressed();

  stats_.patches = static_cast<Eigen::Index>(patches.size());
  stats_.patch_radius = delta;
  double sum_sources = 0.0, sum_targets = 0.0;
  for (const Patch& p : patches) {
    sum_sources += static_cast<double>(p.sources.size());
    sum_targets += static_cast<double>(p.targets.size());
    stats_.max_points_per_patch = std::max<Eigen::Index>(stats_.max_points_per_patch,
                                                         static_cast<Eigen::Index>(p.sources.size()));
  }
  stats_.mean_points_per_patch = sum_sources / static_cast<double>(patches.size());
  stats_.mean_patches_per_target = m > 0 ? sum_targets / static_cast<double>(m) : 0.0;
  stats_.nonzeros = h_.nonZeros();
  stats_.bytes = static_cast<std::size_t>(h_.nonZeros()) * (sizeof(double) + sizeof(int)) +
                 static_cast<std::size_t>(m + 1) * sizeof(int);
}

namespace {

// y_t = sum_e H(t, j_e) x_{j_e} (gather) or x_{j_e} += H(t, j_e) y_t (scatter) over the CSR rows
// of H, with the K components of a point contiguous (x, y column-major K x points). One pass
// over H for all K components; K fixed at compile time for the coupler's 1, 3 and 6 components
// so that the component loop unrolls.
template <int K, bool Scatter>
void csr_pass(const Eigen::SparseMatrix<double, Eigen::RowMajor>& h, int k_runtime, const double* in, double* out) {
  const int k = K > 0 ? K : k_runtime;
  const int* outer = h.outerIndexPtr();
  const int* inner = h.innerIndexPtr();
  const double* value = h.valuePtr();
  for (Eigen::Index t = 0; t < h.rows(); ++t) {
    if constexpr (Scatter) {
      const double* y = in + t * k;
      if constexpr (K > 0) {
        double yt[K];  // a local copy: the compiler cannot know that out does not alias in
        for (int c = 0; c < K; ++c) yt[c] = y[c];
        for (int e = outer[t]; e < outer[t + 1]; ++e) {
          double* x = out + static_cast<Eigen::Index>(inner[e]) * K;
          for (int c = 0; c < K; ++c) x[c] += value[e] * yt[c];
        }
      } else {
        for (int e = outer[t]; e < outer[t + 1]; ++e) {
          double* x = out + static_cast<Eigen::Index>(inner[e]) * k;
          for (int c = 0; c < k; ++c) x[c] += value[e] * y[c];
        }
      }
    } else {
      double acc[K > 0 ? K : 1] = {};
      double* y = out + t * k;
      for (int e = outer[t]; e < outer[t + 1]; ++e) {
        const double* x = in + static_cast<Eigen::Index>(inner[e]) * k;
        if constexpr (K > 0) {
          for (int c = 0; c < K; ++c) acc[c] += value[e] * x[c];
        } else {
          for (int c = 0; c < k; ++c) y[c] += value[e] * x[c];
        }
      }
      if constexpr (K > 0) {
        for (int c = 0; c < K; ++c) y[c] = acc[c];
      }
    }
  }
}

template <bool Scatter>
void csr_pass_any(const Eigen::SparseMatrix<double, Eigen::RowMajor>& h, int k, const double* in, double* out) {
  switch (k) {
    case 1: csr_pass<1, Scatter>(h, k, in, out); break;
    case 3: csr_pass<3, Scatter>(h, k, in, out); break;
    case 6: csr_pass<6, Scatter>(h, k, in, out); break;
    default: csr_pass<0, Scatter>(h, k, in, out); break;
  }
}

}  // namespace

Eigen::MatrixXd PartitionOfUnityInterpolation::apply(const Eigen::MatrixXd& f) const {
  if (f.rows() != source_size()) {
    throw std::invalid_argument("partition-of-unity mapping: " + std::to_string(f.rows()) +
                                " rows of values for " + std::to_string(source_size()) + " source points");
  }
  // f^T (k x n) holds a source point's components contiguously; Eigen's sparse x dense product
  // would pass over H once per component.
  const Eigen::MatrixXd ft = f.transpose();
  Eigen::MatrixXd out_t = Eigen::MatrixXd::Zero(f.cols(), target_size());
  csr_pass_any<false>(h_, static_cast<int>(f.cols()), ft.data(), out_t.data());
  return out_t.transpose();
}

Eigen::MatrixXd PartitionOfUnityInterpolation::apply_transpose(const Eigen::MatrixXd& g) const {
  if (g.rows() != target_size()) {
    throw std::invalid_argument("partition-of-unity mapping (transpose): " + std::to_string(g.rows()) +
                                " rows of values for " + std::to_string(target_size()) + " target points");
  }
  const Eigen::MatrixXd gt = g.transpose();
  Eigen::MatrixXd out_t = Eigen::MatrixXd::Zero(g.cols(), source_size());
  csr_pass_any<true>(h_, static_cast<int>(g.cols()), gt.data(), out_t.data());
  return out_t.transpose();
}

}  // namespace aero::coupler
