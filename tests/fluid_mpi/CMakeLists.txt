# The fluid solver on MPI ranks against the single-block solver (docs/fluid.md, "Parallel (MPI)").
# Only with MPI (AEROELASTIC_HAVE_MPI). Every mpirun restricts Open MPI to shared memory and
# loopback (AEROELASTIC_MPIRUN, top-level CMakeLists.txt; scripts/mpi_lib.sh for the scripts).
if(NOT AEROELASTIC_HAVE_MPI)
  return()
endif()
add_executable(fluid_mpi_check mpi_blocks_check.cpp)
target_link_libraries(fluid_mpi_check PRIVATE fluid_core fluid_mpi)

set(_dir ${CMAKE_CURRENT_BINARY_DIR}/blocks)
file(MAKE_DIRECTORY ${_dir})
# One process, one thread: 146 s to 4 min alone, past 300 s at load 10-15 on the shared 2 cores.
add_test(NAME fluid_mpi_reference COMMAND fluid_mpi_check reference ${_dir})
set_tests_properties(fluid_mpi_reference PROPERTIES LABELS verification ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT ${AERO_TIMEOUT_900}
                     FIXTURES_SETUP fluid_mpi_reference)
# Default set: all cases on 2 ranks (one cut, automatic), the unsteady and free-stream cases on 3
# (automatic); the steady case on 3 and everything on 4 ranks (2x2x1: cuts in i and j, both through
# the planform) are long. (1x2x2, with a zeta cut, stalls the subiterations at the coupled step:
# docs/fluid.md "Parallel (MPI)"; the automatic choice avoids zeta cuts.)
add_test(NAME fluid_mpi_blocks_np2 COMMAND ${AEROELASTIC_MPIRUN} -np 2 $<TARGET_FILE:fluid_mpi_check> compare ${_dir} auto all)
add_test(NAME fluid_mpi_blocks_np3 COMMAND ${AEROELASTIC_MPIRUN} -np 3 $<TARGET_FILE:fluid_mpi_check> compare ${_dir} auto unsteady)
add_test(NAME fluid_mpi_blocks_np3_steady COMMAND ${AEROELASTIC_MPIRUN} -np 3 $<TARGET_FILE:fluid_mpi_check> compare ${_dir} auto all)
add_test(NAME fluid_mpi_blocks_np4 COMMAND ${AEROELASTIC_MPIRUN} -np 4 $<TARGET_FILE:fluid_mpi_check> compare ${_dir} 2x2x1 all)
set_tests_properties(fluid_mpi_blocks_np2 fluid_mpi_blocks_np3 PROPERTIES LABELS verification TIMEOUT ${AERO_TIMEOUT_900}
                     FIXTURES_REQUIRED fluid_mpi_reference PROCESSORS 2)
set_tests_properties(fluid_mpi_blocks_np3_steady fluid_mpi_blocks_np4 PROPERTIES LABELS long TIMEOUT ${AERO_TIMEOUT_1800}
                     FIXTURES_REQUIRED fluid_mpi_reference PROCESSORS 2)

# The coupled run with the fluid on 2 ranks against 1 (scripts/run.sh --fluid-ranks 2).
add_test(NAME fluid_mpi_coupled_ranks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupled_ranks.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_BINARY_DIR}/coupled_ranks)
set_tests_properties(fluid_mpi_coupled_ranks PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_900} PROCESSORS 2)

# Benchmark (not a test): scripts/bench_fluid_mpi.sh.
add_executable(fluid_mpi_bench bench_fluid_mpi.cpp)
target_link_libraries(fluid_mpi_bench PRIVATE fluid_core fluid_mpi)

# A failing flow on 2 ranks: FAILED from rank 0 naming the node and the rank, then MPI_Abort.
add_test(NAME fluid_mpi_failing_ranks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/failing_ranks.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_BINARY_DIR}/failing_ranks)
set_tests_properties(fluid_mpi_failing_ranks PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300} PROCESSORS 2)

# The flow output on several ranks: a .vts piece a rank and one .pvts (docs/fluid.md "Parallel
# (MPI)"), against the one-process .vts of the same flow, on 2 (2x1x1), 3 (3x1x1) and 4 ranks (2x2x1:
# cuts in two directions, pieces meeting at an edge); then ParaView (pvpython) opens the 4-rank
# .pvts as one data set equal to the .vts (skipped, exit 77, where pvpython is not installed).
add_executable(fluid_mpi_vtk_check mpi_vtk_check.cpp)
target_link_libraries(fluid_mpi_vtk_check PRIVATE fluid_case MPI::MPI_CXX)
foreach(_np_choice 2:auto 3:auto 4:2x2x1)
  string(REPLACE ":" ";" _nc ${_np_choice})
  list(GET _nc 0 _np)
  list(GET _nc 1 _choice)
  add_test(NAME fluid_mpi_pvts_np${_np}
           COMMAND ${AEROELASTIC_MPIRUN} -np ${_np} $<TARGET_FILE:fluid_mpi_vtk_check> ${PROJECT_SOURCE_DIR}/configs/delta_wing_coarse.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/pvts_np${_np} ${_choice})
  set_tests_properties(fluid_mpi_pvts_np${_np} PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300} PROCESSORS 2)
endforeach()
set_tests_properties(fluid_mpi_pvts_np4 PROPERTIES FIXTURES_SETUP fluid_mpi_pvts)
add_test(NAME fluid_mpi_pvts_paraview
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pvts_paraview.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pvts_np4)
set_tests_properties(fluid_mpi_pvts_paraview PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_300} SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED fluid_mpi_pvts)

# Sanitizer build: Open MPI has no frame pointers, so its leaks (tests/sanitizers/lsan.supp) are
# matched only with the slow unwinder; every test here runs MPI ranks.
if(AEROELASTIC_SANITIZE)
  get_property(_mpi_tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${_mpi_tests} APPEND PROPERTY ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
endif()
