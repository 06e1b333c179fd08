# Tests of coupler_core (coupler_node/core): mapping, convergence, acceleration, response analysis.
# All fast (label unit); the TPS timing for 3600 points is the benchmark bench_tps_mapping.
add_executable(test_coupler_core
  test_thin_plate_spline.cpp
  test_identity_mapping.cpp
  test_interface_mapping.cpp
  test_convergence_criterion.cpp
  test_acceleration.cpp
  test_predictor.cpp
  test_matrix_pencil.cpp
  test_lco_estimate.cpp
  test_growth_window.cpp
  test_coupled_time_stepping.cpp)
target_link_libraries(test_coupler_core PRIVATE coupler_core aero_geometry GTest::gtest_main)
gtest_discover_tests(test_coupler_core PROPERTIES LABELS unit)
