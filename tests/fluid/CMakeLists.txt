# Fluid core tests. Labels: unit (fast), verification (physics, default run), long (excluded from
# the default run: ctest -L long).
add_executable(fluid_unit_tests test_grid.cpp test_block_decomposition.cpp test_grid_check.cpp test_line_bundles.cpp test_diagonal_sweep.cpp test_io.cpp test_grid_motion.cpp
  test_theodorsen_unit.cpp test_generalized_force.cpp test_flow_diagnostics.cpp test_von_neumann.cpp test_multigrid_levels.cpp)
target_link_libraries(fluid_unit_tests PRIVATE fluid_core fluid_io Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(fluid_unit_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

add_executable(fluid_verification_tests test_free_stream.cpp test_vortex.cpp test_delta_wing.cpp test_multigrid.cpp)
target_link_libraries(fluid_verification_tests PRIVATE fluid_core GTest::gtest_main)
gtest_discover_tests(fluid_verification_tests PROPERTIES LABELS "verification" ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

# Deforming grid: geometric conservation, moving wall, repeatable subiterations, checkpoints.
add_executable(fluid_motion_tests test_deforming_flow.cpp test_temporal_order.cpp test_newton_krylov.cpp test_multigrid_dual_time.cpp
                                  test_subiteration_convergence.cpp)
target_link_libraries(fluid_motion_tests PRIVATE fluid_core fluid_io GTest::gtest_main)
gtest_discover_tests(fluid_motion_tests PROPERTIES LABELS "verification" ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

add_executable(fluid_long_tests test_long.cpp test_multigrid_long.cpp)
target_link_libraries(fluid_long_tests PRIVATE fluid_core GTest::gtest_main)
gtest_discover_tests(fluid_long_tests PROPERTIES LABELS "long" ENVIRONMENT "OMP_NUM_THREADS=2" DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

# Development driver: steady delta wing iterations with residual/force printout.
add_executable(fluid_explore_delta explore_delta.cpp)
target_link_libraries(fluid_explore_delta PRIVATE fluid_core)

# Development driver: fold scan of the grid deformation variants (docs/fluid.md, Deforming grid).
add_executable(fluid_fold_scan fold_scan.cpp)
target_link_libraries(fluid_fold_scan PRIVATE fluid_core)

# Benchmark (not a test): scripts/bench_fluid.sh
add_executable(fluid_bench bench_fluid.cpp)
target_link_libraries(fluid_bench PRIVATE fluid_core benchmark::benchmark)
add_executable(fluid_explore_naca explore_naca.cpp)
target_link_libraries(fluid_explore_naca PRIVATE fluid_core)

# fluid_node --forced-motion command line (tiny grid, a few steps) and its bad-input message.
add_test(NAME fluid_cli_forced_motion
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/forced_motion.sh $<TARGET_FILE:fluid_node>
                 ${PROJECT_SOURCE_DIR}/configs/delta_wing_coarse.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_forced_motion)
set_tests_properties(fluid_cli_forced_motion PROPERTIES LABELS "unit" TIMEOUT ${AERO_TIMEOUT_120})

# Quasi-2D plunging flat plate against Theodorsen (test_theodorsen.cpp) and its exploration driver
# (docs/fluid.md tables).
add_executable(fluid_explore_plate explore_plate.cpp)
target_link_libraries(fluid_explore_plate PRIVATE fluid_core)

# fluid_node in the "coupled" bus mode as a process over loopback DDS, driven by a scripted
# coupler (CouplerLink) in the test; pressures compared with the in-process flow (label integration).
add_executable(fluid_bus_tests test_fluid_bus.cpp)
target_link_libraries(fluid_bus_tests PRIVATE fluid_case aero_transport aero_test_slowdown GTest::gtest_main Threads::Threads)
target_compile_definitions(fluid_bus_tests PRIVATE AERO_FLUID_NODE="$<TARGET_FILE:fluid_node>"
                                                  AERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fluid_bus_tests fluid_node)
gtest_discover_tests(fluid_bus_tests PROPERTIES LABELS integration ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT ${AERO_TIMEOUT_60}
                     DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

# fluid_node --forced-motion --restart: continuing from a checkpoint equals the uninterrupted run.
add_test(NAME fluid_cli_forced_restart
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/forced_restart.sh $<TARGET_FILE:fluid_node>
                 ${PROJECT_SOURCE_DIR}/configs/delta_wing_coarse.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_forced_restart)
set_tests_properties(fluid_cli_forced_restart PROPERTIES LABELS "unit" TIMEOUT ${AERO_TIMEOUT_120})
add_executable(fluid_theodorsen_tests test_theodorsen.cpp)
target_link_libraries(fluid_theodorsen_tests PRIVATE fluid_core GTest::gtest_main)
# The plunge cases take ~20-40 s each on one core: label verification (not unit).
gtest_discover_tests(fluid_theodorsen_tests PROPERTIES LABELS "verification" ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT ${AERO_TIMEOUT_60})

# fluid_node --steady: the round-off floor ends a flow that is steady from the start (alpha = 0).
add_test(NAME fluid_cli_steady_floor
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/steady_floor.sh $<TARGET_FILE:fluid_node>
                 ${PROJECT_SOURCE_DIR}/configs/delta_wing_coarse.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_steady_floor)
set_tests_properties(fluid_cli_steady_floor PROPERTIES LABELS "unit" TIMEOUT ${AERO_TIMEOUT_120})

# Von Neumann analysis of the subiterations (von_neumann.hpp): tables of docs/fluid.md.
add_executable(fluid_von_neumann von_neumann_table.cpp)
target_link_libraries(fluid_von_neumann PRIVATE fluid_core Eigen3::Eigen)

# Forced first-mode motion at 150 mm tip amplitude through a full cycle with the default scheme
# (label long: about 4 minutes on one loaded core).
add_test(NAME fluid_cli_large_amplitude
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/large_amplitude.sh $<TARGET_FILE:fluid_node> $<TARGET_FILE:structure_node>
                 ${PROJECT_SOURCE_DIR}/configs/delta_wing_coarse.toml ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_large_amplitude)
set_tests_properties(fluid_cli_large_amplitude PROPERTIES LABELS "long" TIMEOUT ${AERO_TIMEOUT_1800})

# Development driver: steady coarse delta wing, single grid against FAS multigrid (docs/fluid.md, Multigrid).
add_executable(fluid_explore_multigrid explore_multigrid.cpp)
target_link_libraries(fluid_explore_multigrid PRIVATE fluid_core)
# Development driver: FAS multigrid on the dual-time subiteration of the coarse wing's coupled step.
add_executable(fluid_explore_multigrid_step explore_multigrid_step.cpp)
target_link_libraries(fluid_explore_multigrid_step PRIVATE fluid_core)
