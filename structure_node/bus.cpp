#include "bus.hpp"

#include <stdexcept>

namespace aero::structure {
int run_bus(const cli::NodeArgs&, const config::CaseConfig&) {
  throw std::runtime_error("the structure node's DDS mode is not built yet (foundation issue)");
}
}  // namespace aero::structure
