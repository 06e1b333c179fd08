# Transport: the IDL types and the aero_dds / aero_transport libraries in one process (unit), and
# the round-trip benchmark (not a test: scripts/bench_transport.sh runs it).
add_executable(transport_unit_tests test_command_rules.cpp test_round_trip.cpp test_session.cpp test_transport_check.cpp)
target_link_libraries(transport_unit_tests PRIVATE aero_transport GTest::gmock GTest::gtest_main)
# TransportHandshake.NamesTheNodeThatDidNotAppearAndWhere asserts a wall time (a 0.5 s wait
# given up within 3 s): RUN_SERIAL, like every test that asserts a timing.
gtest_discover_tests(transport_unit_tests TEST_FILTER "-TransportHandshake.NamesTheNodeThatDidNotAppearAndWhere"
  PROPERTIES LABELS unit TIMEOUT ${AERO_TIMEOUT_60}
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
gtest_discover_tests(transport_unit_tests TEST_FILTER "TransportHandshake.NamesTheNodeThatDidNotAppearAndWhere"
  PROPERTIES LABELS unit TIMEOUT ${AERO_TIMEOUT_60} RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

add_executable(bench_transport bench_transport.cpp)
target_link_libraries(bench_transport PRIVATE aero_transport)

# The IDL is standard IDL (docs/protocol.md, "Monitoring a run from another DDS tool"): no two
# identifiers differ only in case, and a second IDL compiler (eProsima fastddsgen) accepts it.
add_test(NAME IdlNoIdentifiersDifferOnlyInCase
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_idl.sh case ${PROJECT_SOURCE_DIR}/idl/aero_bus.idl)
add_test(NAME IdlAcceptedByFastddsgen
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_idl.sh fastddsgen ${PROJECT_SOURCE_DIR}/idl/aero_bus.idl)
set_tests_properties(IdlNoIdentifiersDifferOnlyInCase IdlAcceptedByFastddsgen PROPERTIES LABELS unit TIMEOUT ${AERO_TIMEOUT_120})
set_tests_properties(IdlAcceptedByFastddsgen PROPERTIES SKIP_RETURN_CODE 77)
