#include "config/fluid_section.hpp"

namespace aero::config {

FluidSection read_fluid_section(SectionReader& r) {
  FluidSection f;
  const auto n = r.get_int_array("grid_points", {f.grid_points[0], f.grid_points[1], f.grid_points[2]},
                                 Range::closed(5, 4000), 3);
  for (int d = 0; d < 3; ++d) f.grid_points[static_cast<std::size_t>(d)] = static_cast<int>(n[static_cast<std::size_t>(d)]);
  return f;
}

}  // namespace aero::config
