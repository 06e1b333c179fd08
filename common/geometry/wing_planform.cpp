#include "common/geometry/wing_planform.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aero::geometry {

namespace {
double deg2rad(double d) { return d * std::numbers::pi / 180.0; }
}  // namespace

double CroppedDeltaPlanform::x_le(double y_m) const { return y_m * std::tan(deg2rad(le_sweep_deg)); }

double CroppedDeltaPlanform::x_te(double y_m) const {
  return root_chord_m + y_m * std::tan(deg2rad(te_sweep_deg));
}

void CroppedDeltaPlanform::validate() const {
  std::ostringstream msg;
  if (!(root_chord_m > 0.0)) msg << "root chord must be > 0 m (got " << root_chord_m << ")";
  else if (!(semispan_m > 0.0)) msg << "semispan must be > 0 m (got " << semispan_m << ")";
  else if (!(std::abs(le_sweep_deg) < 89.0) || !(std::abs(te_sweep_deg) < 89.0))
    msg << "sweep angles must lie in (-89, 89) deg (got LE " << le_sweep_deg << ", TE " << te_sweep_deg << ")";
  else if (!(tip_chord_m() > 0.0))
    msg << "the tip chord c_r - b (tan LE - tan TE) = " << tip_chord_m()
        << " m is not positive: reduce the semispan or the sweeps";
  if (!msg.str().empty()) throw std::invalid_argument("planform: " + msg.str());
}

std::vector<double> SurfaceDistribution::chord_fractions() const {
  std::vector<double> s(static_cast<std::size_t>(n_chord));
  for (int i = 0; i < n_chord; ++i) {
    const double t = static_cast<double>(i) / (n_chord - 1);
    s[static_cast<std::size_t>(i)] =
        (1.0 - chord_clustering) * t + chord_clustering * 0.5 * (1.0 - std::cos(std::numbers::pi * t));
  }
  s.front() = 0.0;
  s.back() = 1.0;
  return s;
}

std::vector<double> SurfaceDistribution::span_fractions() const {
  std::vector<double> e(static_cast<std::size_t>(n_span));
  for (int j = 0; j < n_span; ++j) {
    const double t = static_cast<double>(j) / (n_span - 1);
    e[static_cast<std::size_t>(j)] =
        (1.0 - span_clustering) * t + span_clustering * std::sin(0.5 * std::numbers::pi * t);
  }
  e.front() = 0.0;
  e.back() = 1.0;
  return e;
}

void SurfaceDistribution::validate() const {
  std::ostringstream msg;
  if (n_chord < 2 || n_span < 2)
    msg << "need at least 2 points chordwise and spanwise (got " << n_chord << " x " << n_span << ")";
  else if (!(chord_clustering >= 0.0 && chord_clustering <= 1.0))
    msg << "chord clustering must lie in [0, 1] (got " << chord_clustering << ")";
  else if (!(span_clustering >= 0.0 && span_clustering <= 1.0))
    msg << "span clustering must lie in [0, 1] (got " << span_clustering << ")";
  if (!msg.str().empty()) throw std::invalid_argument("surface distribution: " + msg.str());
}

std::vector<SurfacePoint> wing_surface_points(const CroppedDeltaPlanform& planform,
                                              const SurfaceDistribution& dist) {
  planform.validate();
  dist.validate();
  const auto s = dist.chord_fractions();
  const auto e = dist.span_fractions();
  std::vector<SurfacePoint> pts;
  pts.reserve(s.size() * e.size());
  for (int j = 0; j < dist.n_span; ++j) {
    const double y = e[static_cast<std::size_t>(j)] * planform.semispan_m;
    const double xle = planform.x_le(y);
    const double c = planform.chord(y);
    for (int i = 0; i < dist.n_chord; ++i)
      pts.push_back({i, j, xle + s[static_cast<std::size_t>(i)] * c, y});
  }
  return pts;
}

}  // namespace aero::geometry
