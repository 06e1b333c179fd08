# Integration: the three real executables as separate processes over loopback DDS (label
# integration). Each test runs in its own domain and partition, so ctest -j is safe.
add_executable(integration_tests test_three_nodes.cpp)
target_link_libraries(integration_tests PRIVATE GTest::gmock GTest::gtest_main Threads::Threads)
target_compile_definitions(integration_tests PRIVATE
  AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
  AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
add_dependencies(integration_tests fluid_node structure_node coupler_node)
gtest_discover_tests(integration_tests PROPERTIES LABELS integration TIMEOUT 120)
