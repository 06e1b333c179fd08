# Transport: the IDL types and the aero_dds / aero_transport libraries in one process (unit), and
# the round-trip benchmark (not a test: scripts/bench_transport.sh runs it).
add_executable(transport_unit_tests test_round_trip.cpp test_session.cpp test_transport_check.cpp)
target_link_libraries(transport_unit_tests PRIVATE aero_transport GTest::gmock GTest::gtest_main)
gtest_discover_tests(transport_unit_tests PROPERTIES LABELS unit TIMEOUT 60)

add_executable(bench_transport bench_transport.cpp)
target_link_libraries(bench_transport PRIVATE aero_transport)
