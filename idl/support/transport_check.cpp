#include "idl/support/transport_check.hpp"

#include <sstream>
#include <stdexcept>

#include "common/geometry/wing_planform.hpp"

namespace aero::bus::check {

namespace {
double scale(Field f) {
  switch (f) {
    case Field::pressure_jump:
    case Field::loads: return 1.0e4 / 1000003.0;  // [Pa]
    default: return 1.0e-2 / 1000003.0;           // [m] or [rad]
  }
}
}  // namespace

double value(Field field, std::int32_t step, std::int32_t subiteration, std::size_t k) {
  // A cheap integer hash of (field, step, subiteration, k) modulo the prime 1000003.
  const std::uint64_t h = (static_cast<std::uint64_t>(field) * 7919u + static_cast<std::uint64_t>(step) * 104729u +
                           static_cast<std::uint64_t>(subiteration) * 1299709u + k * 15485863u) %
                          1000003u;
  return static_cast<double>(h) * scale(field);
}

void fill(Field field, std::int32_t step, std::int32_t subiteration, std::vector<double>& out) {
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = value(field, step, subiteration, k);
}

void verify(Field field, std::int32_t step, std::int32_t subiteration, const std::vector<double>& got, std::size_t n,
            const std::string& what) {
  if (got.size() != n)
    throw std::runtime_error("transport check: " + what + " at step " + std::to_string(step) + " subiteration " +
                             std::to_string(subiteration) + " has " + std::to_string(got.size()) +
                             " values, expected " + std::to_string(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double want = value(field, step, subiteration, k);
    if (got[k] != want) {
      std::ostringstream o;
      o.precision(17);
      o << "transport check: " << what << " at step " << step << " subiteration " << subiteration << ": value " << k
        << " is " << got[k] << ", expected " << want;
      throw std::runtime_error(o.str());
    }
  }
}

transport::InterfaceMesh structured_mesh(int ni, int nj, std::vector<double> coordinates_m) {
  transport::InterfaceMesh m;
  const int n = ni * nj;
  m.point_ids.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) m.point_ids[static_cast<std::size_t>(k)] = k;
  m.coordinates_m = std::move(coordinates_m);
  m.quads.reserve(static_cast<std::size_t>(4 * (ni - 1) * (nj - 1)));
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      const int a = j * ni + i;
      m.quads.insert(m.quads.end(), {a, a + 1, a + 1 + ni, a + ni});  // counter-clockwise from +z
    }
  return m;
}

transport::InterfaceMesh fluid_mesh(const config::CaseConfig& cfg) {
  const int ni = cfg.fluid.grid_points[0];
  const int nj = cfg.fluid.grid_points[1];
  std::vector<double> xyz;
  xyz.reserve(static_cast<std::size_t>(3 * ni * nj));
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      xyz.insert(xyz.end(), {cfg.case_.planform.root_chord_m * i / (ni - 1), cfg.case_.planform.semispan_m * j / (nj - 1),
                             0.0});
  return structured_mesh(ni, nj, std::move(xyz));
}

transport::InterfaceMesh structure_mesh(const config::CaseConfig& cfg) {
  const auto points = geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface);
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const auto& p : points) xyz.insert(xyz.end(), {p.x_m, p.y_m, 0.0});
  return structured_mesh(cfg.case_.surface.n_chord, cfg.case_.surface.n_span, std::move(xyz));
}

void verify_mesh(const transport::InterfaceMesh& got, const transport::InterfaceMesh& expected,
                 const std::string& what) {
  auto fail = [&](const std::string& detail) {
    throw std::runtime_error("transport check: " + what + ": " + detail);
  };
  if (got.point_ids != expected.point_ids)
    fail(std::to_string(got.point_ids.size()) + " point ids, expected 0.." + std::to_string(expected.point_ids.size() - 1));
  if (got.coordinates_m != expected.coordinates_m) fail("coordinates differ from the case file's");
  if (got.quads != expected.quads) fail("connectivity differs");
}

void Bookkeeping::on_command(const transport::Command& c) {
  using transport::CommandKind;
  const std::int32_t n = c.header.step;
  const std::int32_t p = c.header.subiteration;
  auto fail = [&](const std::string& expected) {
    throw std::runtime_error(std::string("transport check: received ") + to_string(c.kind) + " for step " +
                             std::to_string(n) + " subiteration " + std::to_string(p) + ", expected " + expected);
  };
  switch (c.kind) {
    case CommandKind::subiterate:
      if (n != committed_ + 1) fail("step " + std::to_string(committed_ + 1) + " (committed " + std::to_string(committed_) + ")");
      if (p != (step_ == n ? sub_ + 1 : 1)) fail("subiteration " + std::to_string(step_ == n ? sub_ + 1 : 1));
      step_ = n;
      sub_ = p;
      ++subiterations_;
      break;
    case CommandKind::commit:
      if (n != committed_ + 1 || step_ != n || sub_ < 1)
        fail("a COMMIT only of step " + std::to_string(committed_ + 1) + " after at least one subiteration");
      committed_ = n;
      break;
    default: break;
  }
}

}  // namespace aero::bus::check
