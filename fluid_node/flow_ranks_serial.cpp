// start_flow_ranks() of a fluid_node built without MPI (-DAEROELASTIC_MPI=OFF or no MPI found).
#include "common/error/failure.hpp"
#include "fluid_node/flow_ranks.hpp"

namespace aero::fluid {

std::unique_ptr<FlowRanks> start_flow_ranks(const StructuredGrid&, const std::string&) {
  if (started_on_several_ranks())
    throw Failure(
        ExitCode::usage,
        "fluid_node: started by mpirun on several ranks, but this fluid_node was built without MPI "
        "(install libopenmpi-dev with scripts/setup.sh and configure again; cmake -DAEROELASTIC_MPI=ON)");
  return nullptr;
}

}  // namespace aero::fluid
