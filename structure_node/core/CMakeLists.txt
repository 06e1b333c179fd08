# structure_core: the shell model (mesh, material, element, assembly, solvers, modes). No DDS, no
# configuration files, no file I/O.
find_package(Spectra REQUIRED PATHS /usr/share/spectra/cmake)

# SuiteSparse 5.12 (Debian libsuitesparse-dev) ships no CMake config: find the libraries directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(_lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
  list(APPEND STRUCTURE_SUITESPARSE_LIBS ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)

add_library(structure_core
  material.cpp
  element_frame.cpp
  membrane_qm6.cpp
  plate_dkq.cpp
  shell_element.cpp
  shell_mesh.cpp
  mesh_quality.cpp
  dof_map.cpp
  sparse_assembler.cpp
  corotational_element.cpp
  von_karman_element.cpp
  follower_pressure.cpp
  nonlinear_shell_model.cpp
  newton_statics.cpp
  newmark.cpp
  structural_stepper.cpp
  linear_shell_model.cpp
  modal_analysis.cpp
  linear_statics.cpp
  surface_strain.cpp)
target_include_directories(structure_core PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(structure_core PUBLIC aero_geometry Eigen3::Eigen Spectra::Spectra
  ${STRUCTURE_SUITESPARSE_LIBS} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
