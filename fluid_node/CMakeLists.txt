# fluid_node: the fluid_core library (core/, no DDS, no config, no files), fluid_io (io/: PLOT3D,
# VTK, JSON) and the executable.
#   main.cpp        argument parsing and dispatch (common/cli/node_main.hpp)
#   standalone.cpp  standalone modes (no DDS): see run_standalone() in standalone.hpp
#   bus.cpp         the node on the DDS bus: see run_bus() in bus.hpp (transport check; dispatch)
#   coupled_bus.cpp the "coupled" bus mode: see run_coupled() in coupled_bus.hpp
#   case_setup.cpp  library fluid_case: grid, scheme, scales, steady start from the case file
#                   (shared by the modes and the tests)
add_subdirectory(core)
add_subdirectory(io)
if(AEROELASTIC_HAVE_MPI)
  add_subdirectory(mpi)
endif()
add_library(fluid_case case_setup.cpp)
target_link_libraries(fluid_case PUBLIC aero_common fluid_core fluid_io)
add_executable(fluid_node main.cpp standalone.cpp bus.cpp coupled_bus.cpp flow_ranks.cpp)
target_link_libraries(fluid_node PRIVATE aero_common fluid_core fluid_io fluid_case aero_transport)
# flow_ranks.hpp: over MPI (mpi/flow_ranks_mpi.cpp) when built with MPI, else one process only.
if(AEROELASTIC_HAVE_MPI)
  target_link_libraries(fluid_node PRIVATE fluid_node_mpi)
else()
  target_sources(fluid_node PRIVATE flow_ranks_serial.cpp)
endif()
