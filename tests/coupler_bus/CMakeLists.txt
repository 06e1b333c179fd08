# Tests of the coupler's loop and outputs (coupler_node/loop, coupler_node/postprocess), without
# DDS: the time-step loop with analytic solver callbacks, history/summary writing and reading,
# the response analysis on synthetic histories (label unit); the postprocess executable and
# scripts/postprocess.sh as processes (label integration).
add_executable(coupler_loop_tests
  test_coupling_loop.cpp
  test_run_outputs.cpp
  test_progress_meter.cpp
  test_response_report.cpp
  test_loop_config.cpp
  test_coupler_checkpoint.cpp
  test_step_timing.cpp)
target_link_libraries(coupler_loop_tests PRIVATE coupler_loop GTest::gtest_main)
gtest_discover_tests(coupler_loop_tests PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

add_executable(postprocess_cli_tests test_postprocess_cli.cpp)
target_link_libraries(postprocess_cli_tests PRIVATE coupler_loop GTest::gtest_main)
target_compile_definitions(postprocess_cli_tests PRIVATE
  AERO_POSTPROCESS="$<TARGET_FILE:postprocess>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(postprocess_cli_tests postprocess)
gtest_discover_tests(postprocess_cli_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_60}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# The coupler's "coupled" bus mode against analytic stand-ins of the two physics nodes (a test
# of the coupler's DDS side, not physics), as processes over loopback DDS (label integration).
add_executable(coupler_bus_standin standin_node.cpp)
target_link_libraries(coupler_bus_standin PRIVATE aero_common aero_transport)
add_executable(coupled_mode_tests test_coupled_mode.cpp)
target_link_libraries(coupled_mode_tests PRIVATE coupler_loop GTest::gtest_main Threads::Threads aero_test_slowdown)
target_compile_definitions(coupled_mode_tests PRIVATE
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(coupled_mode_tests coupler_node coupler_bus_standin)
gtest_discover_tests(coupled_mode_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# Restart of a coupled run ([coupler] restart_step) with the stand-ins (label integration).
add_executable(coupled_restart_tests test_coupled_restart.cpp)
target_link_libraries(coupled_restart_tests PRIVATE coupler_loop GTest::gtest_main Threads::Threads aero_test_slowdown)
target_compile_definitions(coupled_restart_tests PRIVATE
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(coupled_restart_tests coupler_node coupler_bus_standin)
gtest_discover_tests(coupled_restart_tests PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# scripts/run.sh with the stand-ins behind the node names: progress, postprocess, --restart,
# and the faults (killed structure node, FAILED with NaN) (label integration).
add_executable(run_script_tests test_run_script.cpp)
target_link_libraries(run_script_tests PRIVATE coupler_loop GTest::gtest_main Threads::Threads aero_test_slowdown)
target_compile_definitions(run_script_tests PRIVATE
  AERO_COUPLER_NODE="$<TARGET_FILE:coupler_node>"
  AERO_STANDIN="$<TARGET_FILE:coupler_bus_standin>"
  AERO_POSTPROCESS="$<TARGET_FILE:postprocess>"
  AERO_RUN_SUMMARY="$<TARGET_FILE:run_summary>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(run_script_tests coupler_node coupler_bus_standin postprocess run_summary)
# The kill test asserts a detection time (lease + 1 s): RUN_SERIAL.
gtest_discover_tests(run_script_tests TEST_FILTER "-RunScript.Killed*" PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_400}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
gtest_discover_tests(run_script_tests TEST_FILTER "RunScript.Killed*"
  PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_400} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# The real physics nodes in the coupled mode through scripts/run.sh: restart and faults
# (label integration; never skipped).
add_executable(real_nodes_coupled_tests test_real_nodes_coupled.cpp)
target_link_libraries(real_nodes_coupled_tests PRIVATE coupler_loop GTest::gtest_main Threads::Threads aero_test_slowdown)
target_compile_definitions(real_nodes_coupled_tests PRIVATE
  AERO_BIN_DIR="$<TARGET_FILE_DIR:coupler_node>"
  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(real_nodes_coupled_tests coupler_node fluid_node structure_node run_summary)
# The kill test asserts a detection time (lease + 1 s): RUN_SERIAL.
gtest_discover_tests(real_nodes_coupled_tests TEST_FILTER "-RealNodeFaults.Killed*"
  PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
gtest_discover_tests(real_nodes_coupled_tests TEST_FILTER "RealNodeFaults.Killed*"
  PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
