# Integration: the three real executables as separate processes over loopback DDS (label
# integration). Each test runs in its own domain and partition, so ctest -j is safe.
add_executable(integration_tests test_three_nodes.cpp)
target_link_libraries(integration_tests PRIVATE aero_error GTest::gmock GTest::gtest_main Threads::Threads)
target_compile_definitions(integration_tests PRIVATE
  AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
  AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
add_dependencies(integration_tests fluid_node structure_node coupler_node)
# The fault tests assert detection times (lease + 1 s): RUN_SERIAL, so that the default suite never
# runs them beside other tests (they also hold with a CPU-bound process on every core:
# docs/protocol.md, "Failures").
gtest_discover_tests(integration_tests TEST_FILTER "-IntegrationFaults.Killed*:IntegrationFaults.Stopped*"
  PROPERTIES LABELS integration TIMEOUT 120)
gtest_discover_tests(integration_tests TEST_FILTER "IntegrationFaults.Killed*:IntegrationFaults.Stopped*"
  PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)

# The coupled mode of the three real executables on a small delta-wing case (regression,
# structural-model swap, restart).
add_executable(coupled_run_tests test_coupled_run.cpp)
target_link_libraries(coupled_run_tests PRIVATE GTest::gmock GTest::gtest_main Threads::Threads)
target_compile_definitions(coupled_run_tests PRIVATE
  AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
  AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
add_dependencies(coupled_run_tests fluid_node structure_node coupler_node)
gtest_discover_tests(coupled_run_tests PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

# Runs on one machine never cross: a second run with a running run's domain and run id is
# refused; two coupled runs side by side (stand-ins of tests/coupler_bus) equal each run alone.
if(TARGET coupler_bus_standin)
  add_executable(run_isolation_tests test_run_isolation.cpp)
  target_link_libraries(run_isolation_tests PRIVATE GTest::gmock GTest::gtest_main Threads::Threads)
  target_compile_definitions(run_isolation_tests PRIVATE
    AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
    AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
    AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
    AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
    AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
  add_dependencies(run_isolation_tests fluid_node structure_node coupler_node coupler_bus_standin)
  gtest_discover_tests(run_isolation_tests PROPERTIES LABELS integration TIMEOUT 300)

  # A node that computes when its coupler goes still stops within the lease + 1 s (its watchdog):
  # a detection time, RUN_SERIAL.
  add_executable(busy_node_tests test_busy_node.cpp)
  target_link_libraries(busy_node_tests PRIVATE GTest::gmock GTest::gtest_main Threads::Threads)
  target_compile_definitions(busy_node_tests PRIVATE
    AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
    AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
    AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
  add_dependencies(busy_node_tests coupler_node coupler_bus_standin)
  gtest_discover_tests(busy_node_tests PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# Soak (label long: about 3 minutes on a loaded 2-core machine): 100,000 baseline-size exchanges in the transport-check mode.
add_executable(integration_soak_tests test_soak.cpp)
target_link_libraries(integration_soak_tests PRIVATE GTest::gmock GTest::gtest_main Threads::Threads)
target_compile_definitions(integration_soak_tests PRIVATE
  AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
  AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
add_dependencies(integration_soak_tests fluid_node structure_node coupler_node)
gtest_discover_tests(integration_soak_tests PROPERTIES LABELS long TIMEOUT 3600 RUN_SERIAL TRUE)

# DDS Security: the material of scripts/make_security.sh, refusals, permissions.
add_executable(security_tests test_security.cpp)
target_link_libraries(security_tests PRIVATE aero_transport GTest::gmock GTest::gtest_main Threads::Threads)
target_compile_definitions(security_tests PRIVATE
  AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
  AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
add_dependencies(security_tests fluid_node structure_node coupler_node)
gtest_discover_tests(security_tests PROPERTIES LABELS integration TIMEOUT 180)
