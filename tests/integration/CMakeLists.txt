# Integration: the three real executables as separate processes over loopback DDS (label
# integration). Each test runs in its own domain and partition, so ctest -j is safe.

# A gtest executable that starts the three node executables (and, with STANDIN, the analytic
# stand-ins of tests/coupler_bus): their paths and the source folder compiled in.
function(node_test_executable name)
  cmake_parse_arguments(arg "STANDIN" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} aero_test_slowdown GTest::gmock GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
    AERO_STRUCTURE_NODE="$<TARGET_FILE:structure_node>"
    AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
    AERO_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
  add_dependencies(${name} fluid_node structure_node coupler_node)
  if(arg_STANDIN)
    target_compile_definitions(${name} PRIVATE AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>")
    add_dependencies(${name} coupler_bus_standin)
  endif()
endfunction()

node_test_executable(integration_tests SOURCES test_three_nodes.cpp LIBS aero_error)
# The fault tests assert detection times (lease + 1 s): RUN_SERIAL, so that the default suite never
# runs them beside other tests (they also hold with a CPU-bound process on every core:
# docs/protocol.md, "Failures").
gtest_discover_tests(integration_tests TEST_FILTER "-IntegrationFaults.Killed*:IntegrationFaults.Stopped*"
  PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
gtest_discover_tests(integration_tests TEST_FILTER "IntegrationFaults.Killed*:IntegrationFaults.Stopped*"
  PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# The coupled mode of the three real executables on a small delta-wing case (regression,
# structural-model swap, restart).
node_test_executable(coupled_run_tests SOURCES test_coupled_run.cpp)
gtest_discover_tests(coupled_run_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600}
  ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# Runs on one machine never cross: a second run with a running run's domain and run id is
# refused; two coupled runs side by side (stand-ins) equal each run alone.
node_test_executable(run_isolation_tests STANDIN SOURCES test_run_isolation.cpp)
gtest_discover_tests(run_isolation_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# A node that computes when its coupler goes still stops within the lease + 1 s (its watchdog):
# a detection time, RUN_SERIAL.
node_test_executable(busy_node_tests STANDIN SOURCES test_busy_node.cpp)
gtest_discover_tests(busy_node_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# Soak (label long: about 3 minutes on a loaded 2-core machine): 100,000 baseline-size exchanges
# in the transport-check mode.
node_test_executable(integration_soak_tests SOURCES test_soak.cpp)
gtest_discover_tests(integration_soak_tests PROPERTIES LABELS long TIMEOUT ${AERO_TIMEOUT_3600} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# DDS Security: the material of scripts/make_security.sh, refusals, permissions.
node_test_executable(security_tests SOURCES test_security.cpp LIBS aero_transport)
gtest_discover_tests(security_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_180}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# scripts/run.sh --continue-from OLD_RUN --from-step K: the real nodes on the short coarse case
# (the same q equals the plain restart; another q changes the steps after K) and, with the
# stand-ins, the refusals, the bad command lines and the post-processing of a continuation.
node_test_executable(continuation_tests STANDIN SOURCES test_continuation.cpp LIBS aero_common)
target_compile_definitions(continuation_tests PRIVATE
  AERO_POSTPROCESS="$<TARGET_FILE:postprocess>"
  AERO_RUN_SUMMARY="$<TARGET_FILE:run_summary>")
add_dependencies(continuation_tests postprocess run_summary)
gtest_discover_tests(continuation_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300}
  ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
