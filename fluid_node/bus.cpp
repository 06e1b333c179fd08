#include "bus.hpp"

#include <stdexcept>

namespace aero::fluid {
int run_bus(const cli::NodeArgs&, const config::CaseConfig&) {
  throw std::runtime_error("the fluid node's DDS mode is not built yet (foundation issue)");
}
}  // namespace aero::fluid
