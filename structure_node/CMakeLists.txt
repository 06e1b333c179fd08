# structure_node: the structure_core library (core/, no DDS, no config, no files), the
# structure_io library (io/: VTK, Gmsh) and the executable.
#   main.cpp        argument parsing and dispatch (common/cli/node_main.hpp)
#   standalone.cpp  standalone modes (no DDS): see run_standalone() in standalone.hpp
#   free_vibration.cpp  standalone --free-vibration (Newmark from the command line)
#   bus.cpp         the node on the DDS bus: see run_bus() in bus.hpp; coupled_bus.cpp its
#                   "coupled" mode
# structure_setup (library, also used by the tests): the model, damping and initial condition
# from the case file (model_setup, initial_condition) and the node's checkpoint file.
add_subdirectory(core)
add_subdirectory(io)
add_library(structure_setup model_setup.cpp initial_condition.cpp node_checkpoint.cpp)
target_link_libraries(structure_setup PUBLIC aero_common structure_core structure_io)
add_executable(structure_node main.cpp standalone.cpp free_vibration.cpp bus.cpp coupled_bus.cpp)
target_link_libraries(structure_node PRIVATE aero_common structure_core structure_io structure_setup aero_transport)
add_subdirectory(bench)
