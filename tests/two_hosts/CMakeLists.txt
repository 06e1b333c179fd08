# scripts/run_two_hosts.sh: the three nodes on two network namespaces joined by a veth pair, with
# unicast DDS (label integration). Needs root and `ip netns`; skipped with the reason otherwise.
if(TARGET coupler_node AND TARGET fluid_node AND TARGET structure_node AND TARGET coupler_bus_standin)
  add_executable(test_two_hosts test_two_hosts.cpp)
  target_link_libraries(test_two_hosts PRIVATE aero_transport GTest::gtest_main Threads::Threads)
  target_compile_definitions(test_two_hosts PRIVATE
    AERO_BIN_DIR="$<TARGET_FILE_DIR:coupler_node>"
    AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
    AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
    AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_two_hosts fluid_node structure_node coupler_node coupler_bus_standin run_summary)
  gtest_discover_tests(test_two_hosts PROPERTIES LABELS integration TIMEOUT 600)
endif()
