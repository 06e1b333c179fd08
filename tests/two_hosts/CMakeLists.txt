# scripts/run_two_hosts.sh: the three nodes on two network namespaces joined by a veth pair, with
# unicast DDS (label integration). Needs root and `ip netns`; skipped with the reason otherwise.
add_executable(two_hosts_tests test_two_hosts.cpp)
target_link_libraries(two_hosts_tests PRIVATE aero_transport aero_test_slowdown GTest::gtest_main Threads::Threads)
target_compile_definitions(two_hosts_tests PRIVATE
  AERO_BIN_DIR="$<TARGET_FILE_DIR:coupler_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(two_hosts_tests fluid_node structure_node coupler_node coupler_bus_standin run_summary)
gtest_discover_tests(two_hosts_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
