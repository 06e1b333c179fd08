#include "config/coupler_section.hpp"

namespace aero::config {

CouplerSection read_coupler_section(SectionReader& r) {
  CouplerSection c;
  c.steps = static_cast<int>(r.get_int("steps", c.steps, Range::closed(0, 100000000)));
  c.dt_s = r.get_double("dt_s", c.dt_s, Range::positive());
  c.min_subiterations = static_cast<int>(r.get_int("min_subiterations", c.min_subiterations, Range::closed(1, 1000)));
  c.max_subiterations = static_cast<int>(r.get_int("max_subiterations", c.max_subiterations, Range::closed(1, 1000)));
  if (c.max_subiterations < c.min_subiterations)
    throw ConfigError(r.where("max_subiterations") + ": max_subiterations (" + std::to_string(c.max_subiterations) +
                      ") must be >= min_subiterations (" + std::to_string(c.min_subiterations) + ")");
  c.node_timeout_s = r.get_double("node_timeout_s", c.node_timeout_s, Range::positive());
  c.liveliness_lease_s = r.get_double("liveliness_lease_s", c.liveliness_lease_s, Range::closed(0.1, 60.0));
  return c;
}

}  // namespace aero::config
