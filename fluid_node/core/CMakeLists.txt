# fluid_core: the Euler solver (grid, metrics, fluxes, dissipation, implicit sweeps, boundary
# conditions, forces). No DDS, no configuration files, no file I/O.
add_library(fluid_core
  grid.cpp
  block_decomposition.cpp
  grid_check.cpp
  grid_generation.cpp
  metrics.cpp
  line_bundles.cpp
  flux_difference.cpp
  diagonal_sweep.cpp
  euler_solver.cpp
  newton_krylov.cpp
  boundary_conditions.cpp
  forces.cpp
  grid_motion.cpp
  deforming_flow.cpp
  forced_motion.cpp
  flow_diagnostics.cpp
  multigrid_levels.cpp
  multigrid.cpp)
# sqrt without errno: lets the line passes' lane loops vectorise (the solver never reads errno).
target_compile_options(fluid_core PRIVATE -fno-math-errno)
target_link_libraries(fluid_core PUBLIC aero_geometry OpenMP::OpenMP_CXX)
