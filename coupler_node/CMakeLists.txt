# coupler_node: the coupler_core library (core/: mapping, acceleration, convergence; no DDS, no
# config, no files) and the executable (main.cpp dispatch, bus.cpp the coupling loop on DDS).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()
add_executable(coupler_node main.cpp bus.cpp)
target_include_directories(coupler_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupler_node PRIVATE aero_common)
if(TARGET coupler_core)
  target_link_libraries(coupler_node PRIVATE coupler_core)
endif()
if(TARGET aero_transport)
  target_link_libraries(coupler_node PRIVATE aero_transport)
endif()
