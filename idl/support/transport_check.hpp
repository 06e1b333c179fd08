#pragma once
// The "transport check" bus mode: honest scaffolding, NOT a solver. Until the physics issues put
// the real fluid, structure and coupling scheme in, the three nodes run the real protocol
// (handshake, meshes, commands, every data topic at full size) with synthetic fields: every value
// is a deterministic function of (field, step, subiteration, index), written by the sender and
// recomputed and compared exactly by the receiver, together with the step/subiteration
// bookkeeping. A wrong, stale, reordered or truncated sample is an error naming it.
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/case_config.hpp"
#include "idl/transport/messages.hpp"

namespace aero::bus::check {

inline constexpr const char* kMode = "transport-check";

enum class Field { fluid_translation,
                   fluid_rotation,
                   pressure_jump,
                   loads,
                   structure_translation,
                   structure_rotation };

/// The synthetic value of entry `k` (flat index into the array, e.g. 3 point + component) of
/// `field` at (step, subiteration), in the field's unit: translation [m] in [0, 0.01),
/// rotation [rad] in [0, 0.01), pressure jump [Pa] in [0, 1e4). Exact (integer arithmetic, then
/// one scaling), so the receiver can compare with ==.
double value(Field field, std::int32_t step, std::int32_t subiteration, std::size_t k);

/// Fills `out` (its size is kept) with value(field, step, subiteration, k).
void fill(Field field, std::int32_t step, std::int32_t subiteration, std::vector<double>& out);

/// Throws std::runtime_error naming `what`, the entry, the received and the expected value when
/// `got` has another length than `n` or an entry differs from value(field, ...).
void verify(Field field, std::int32_t step, std::int32_t subiteration, const std::vector<double>& got, std::size_t n,
            const std::string& what);

/// A structured ni x nj quad mesh from coordinates (x, y, z per point, j-major: index j ni + i) [m].
transport::InterfaceMesh structured_mesh(int ni, int nj, std::vector<double> coordinates_m);

/// The fluid's interface mesh in this mode: a placeholder plane of grid_points[0] x
/// grid_points[1] points, uniform over [0, root chord] x [0, semispan], z = 0 [m]. (The fluid
/// issue replaces it by the surface points of its grid.)
transport::InterfaceMesh fluid_mesh(const config::CaseConfig& cfg);

/// The structure's interface mesh: the shared wing-surface points of [case]
/// (geometry::wing_surface_points), z = 0 [m].
transport::InterfaceMesh structure_mesh(const config::CaseConfig& cfg);

/// Throws std::runtime_error naming `what` when `got` differs from `expected` (ids, coordinates,
/// connectivity).
void verify_mesh(const transport::InterfaceMesh& got, const transport::InterfaceMesh& expected,
                 const std::string& what);

/// The node side's step/subiteration bookkeeping: SUBITERATE(n+1, p) must follow COMMIT(n) with
/// p = 1, or SUBITERATE(n+1, p-1); COMMIT(n+1) must follow a SUBITERATE(n+1, p).
class Bookkeeping {
 public:
  /// Throws std::runtime_error naming the command and what was expected.
  void on_command(const transport::Command& c);
  [[nodiscard]] std::int32_t committed_step() const { return committed_; }
  [[nodiscard]] long subiterations() const { return subiterations_; }

 private:
  std::int32_t committed_ = 0;
  std::int32_t step_ = 0;
  std::int32_t sub_ = 0;
  long subiterations_ = 0;
};

}  // namespace aero::bus::check
