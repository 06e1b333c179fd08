# fluid_mpi: the BlockExchange of fluid_core over MPI ranks (docs/fluid.md, "Parallel (MPI)").
# Built only when MPI is found (AEROELASTIC_HAVE_MPI); fluid_core itself knows no MPI.
add_library(fluid_mpi mpi_block_exchange.cpp)
# The fluid node's FlowRanks over MPI (fluid_node/flow_ranks.hpp), linked into fluid_node.
add_library(fluid_node_mpi flow_ranks_mpi.cpp)
target_link_libraries(fluid_node_mpi PUBLIC fluid_mpi)
target_link_libraries(fluid_mpi PUBLIC fluid_core MPI::MPI_CXX)
