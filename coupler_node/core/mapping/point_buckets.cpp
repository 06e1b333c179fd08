#include "coupler_node/core/mapping/point_buckets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aero::coupler {

PointBuckets::PointBuckets(const PointMatrix& points, double radius_m)
    : points_(points), radius_m_(radius_m) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("PointBuckets: the search radius must be positive and finite");
  }
  cells_.reserve(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index p = 0; p < points.rows(); ++p) {
    cells_[key(cell_of(points(p, 0)), cell_of(points(p, 1)), cell_of(points(p, 2)))].push_back(
        static_cast<int>(p));
  }
}

std::int64_t PointBuckets::cell_of(double c) const {
  return static_cast<std::int64_t>(std::floor(c / radius_m_));
}

std::uint64_t PointBuckets::key(std::int64_t i, std::int64_t j, std::int64_t k) {
  // Mix the three cell indices (collisions only cost extra distance checks, never wrong answers).
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL;
  h ^= static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
  return h;
}

void PointBuckets::all_within(const Eigen::Vector3d& q, std::vector<int>& out) const {
  out.clear();
  const std::int64_t ci = cell_of(q.x()), cj = cell_of(q.y()), ck = cell_of(q.z());
  const double r2 = radius_m_ * radius_m_;
  for (std::int64_t di = -1; di <= 1; ++di) {
    for (std::int64_t dj = -1; dj <= 1; ++dj) {
      for (std::int64_t dk = -1; dk <= 1; ++dk) {
        const auto it = cells_.find(key(ci + di, cj + dj, ck + dk));
        if (it == cells_.end()) continue;
        for (int p : it->second) {
          if ((points_.row(p).transpose() - q).squaredNorm() <= r2) out.push_back(p);
        }
      }
    }
  }
  // A hash collision can list a point twice (two cells with one key): keep each once.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

int PointBuckets::nearest_within(const Eigen::Vector3d& q, double& distance_m) const {
  std::vector<int> candidates;
  all_within(q, candidates);
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int p : candidates) {
    const double d2 = (points_.row(p).transpose() - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = p;
    }
  }
  distance_m = best >= 0 ? std::sqrt(best_d2) : std::numeric_limits<double>::infinity();
  return best;
}

}  // namespace aero::coupler
