# fluid_node: the fluid_core library (core/, no DDS, no config, no files), fluid_io (io/: PLOT3D,
# VTK, JSON) and the executable.
#   main.cpp        argument parsing and dispatch (common/cli/node_main.hpp)
#   standalone.cpp  standalone modes (no DDS): see run_standalone() in standalone.hpp
#   bus.cpp         the node on the DDS bus: see run_bus() in bus.hpp
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()
add_subdirectory(io)
add_executable(fluid_node main.cpp standalone.cpp bus.cpp)
target_include_directories(fluid_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fluid_node PRIVATE aero_common fluid_io)
if(TARGET fluid_core)
  target_link_libraries(fluid_node PRIVATE fluid_core)
endif()
if(TARGET aero_transport)
  target_link_libraries(fluid_node PRIVATE aero_transport)
endif()
