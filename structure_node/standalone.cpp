#include "standalone.hpp"

namespace aero::structure {
const std::vector<cli::FlagSpec>& standalone_flags() {
  static const std::vector<cli::FlagSpec> flags;
  return flags;
}
bool wants_standalone(const cli::NodeArgs&) { return false; }
int run_standalone(const cli::NodeArgs&, const config::CaseConfig&) { return 2; }
}  // namespace aero::structure
