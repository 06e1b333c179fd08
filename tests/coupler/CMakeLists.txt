# Tests of coupler_core (coupler_node/core): mapping, convergence, acceleration, response analysis.
# All fast (label unit); the TPS timing for 3600 points is the benchmark bench_tps_mapping.
add_executable(coupler_core_tests
  test_thin_plate_spline.cpp
  test_partition_of_unity.cpp
  test_identity_mapping.cpp
  test_interface_mapping.cpp
  test_convergence_criterion.cpp
  test_acceleration.cpp
  test_predictor.cpp
  test_matrix_pencil.cpp
  test_lco_estimate.cpp
  test_growth_window.cpp
  test_coupled_time_stepping.cpp)
target_link_libraries(coupler_core_tests PRIVATE coupler_core aero_geometry GTest::gtest_main)
gtest_discover_tests(coupler_core_tests PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# The mappings on the delta wing's mode shapes: Gmsh structural meshes (262, 1260 elements)
# against the baseline's fluid wing-surface points, partition of unity against the dense TPS
# (docs/coupling.md quotes the printed table). Needs the structure's modal analysis and Gmsh.
add_executable(coupler_mode_shape_tests test_mapping_mode_shapes.cpp)
target_link_libraries(coupler_mode_shape_tests PRIVATE coupler_core structure_io GTest::gtest_main)
gtest_discover_tests(coupler_mode_shape_tests PROPERTIES LABELS verification
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})
