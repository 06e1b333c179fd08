#pragma once
#include <array>

#include "config/config_reader.hpp"

namespace aero::config {

/// [fluid]: the fluid node's settings. Documented key by key in docs/configuration.md.
struct FluidSection {
  std::array<int, 3> grid_points{141, 109, 161};  ///< grid points (i streamwise, j spanwise, k normal) [-]
};

FluidSection read_fluid_section(SectionReader& r);

}  // namespace aero::config
