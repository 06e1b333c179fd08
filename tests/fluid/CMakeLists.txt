# Fluid core tests. Labels: unit (fast), verification (physics, default run), long (excluded).
add_executable(fluid_unit_tests test_grid.cpp test_free_stream.cpp)
target_link_libraries(fluid_unit_tests PRIVATE fluid_core GTest::gtest_main)
gtest_discover_tests(fluid_unit_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
