#include "bus.hpp"

#include <stdexcept>

namespace aero::coupler {
int run_bus(const cli::NodeArgs&, const config::CaseConfig&) {
  throw std::runtime_error("the coupler's DDS mode is not built yet (foundation issue)");
}
}  // namespace aero::coupler
