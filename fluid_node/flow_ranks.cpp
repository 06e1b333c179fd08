#include "fluid_node/flow_ranks.hpp"

#include <cstdlib>
#include <string>

namespace aero::fluid {

bool started_on_several_ranks() {
  // Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE in every rank's environment.
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  return n != nullptr && std::atoi(n) > 1;
}

}  // namespace aero::fluid
