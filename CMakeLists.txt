# Aeroelastic LCO solver: fluid (Euler), structure (shells) and coupler as three DDS processes.
cmake_minimum_required(VERSION 3.20)
project(aeroelastic_lco VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native makes the binaries fast on this machine and possibly unusable on another CPU.
# Portable binaries: cmake -DAEROELASTIC_NATIVE=OFF (or scripts/setup.sh --portable).
option(AEROELASTIC_NATIVE "Compile Release builds with -O3 -march=native" ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(AEROELASTIC_NATIVE)
  string(APPEND CMAKE_CXX_FLAGS_RELEASE " -march=native")
endif()

# aero_warnings: the warning flags of the project, one interface target that every target of the
# project links (link_libraries below, before any target is made; the libraries found with
# find_package keep their own). GCC 12 with -march=native (AVX-512) reports "'__Y' is used
# uninitialized" and "may be used uninitialized" inside its own avx512fintrin.h wherever Eigen's
# vectorized kernels are inlined (about 1000 lines of a clean build): false positives of the
# compiler (GCC bug 105593: the `__m256d __Y = __Y;` "undefined value" idiom of its intrinsics
# headers; fixed in GCC 12.3), so GCC before 12.3 builds without those two warnings; later GCC
# and clang keep them.
add_library(aero_warnings INTERFACE)
target_compile_options(aero_warnings INTERFACE -Wall -Wextra -Wpedantic
  "$<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,12.3>>:-Wno-maybe-uninitialized;-Wno-uninitialized>")
link_libraries(aero_warnings)

# One include root: every target includes the project's headers by their path from the repository
# root ("fluid_node/core/euler_solver.hpp", "common/config/case_config.hpp"); no target adds its
# own folders. scripts/include_root.py --check (test IncludesAreFromTheRepositoryRoot) names an
# include written otherwise, --apply rewrites it. What a core may use is what it links: fluid_core,
# structure_core and coupler_core link no DDS, configuration or file library (their CMakeLists.txt).
include_directories(${PROJECT_SOURCE_DIR})

# Without the tests (and without GoogleTest): cmake -DAEROELASTIC_BUILD_TESTS=OFF; the nodes, the
# tools and the benchmarks are built as usual.
option(AEROELASTIC_BUILD_TESTS "Build the tests (tests/, needs GoogleTest)" ON)

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (the nodes, the unit and the
# integration tests): scripts/sanitize.sh configures build-asan with it, builds and runs the tests.
# Any report stops the process with a non-zero exit (-fno-sanitize-recover), so a test that hits
# one fails.
option(AEROELASTIC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets of the file readers (tests/fuzz): clang only, every target instrumented for
# coverage with ASan + UBSan; scripts/fuzz.sh configures such a build and runs them.
option(AEROELASTIC_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(AEROELASTIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AEROELASTIC_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AEROELASTIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
if(AEROELASTIC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark REQUIRED)
# MPI (Open MPI from Debian): the fluid node over several ranks (fluid_node/mpi, docs/fluid.md
# "Parallel (MPI)"). Built when found; -DAEROELASTIC_MPI=OFF leaves it out (the node then runs
# on one process, as before).
option(AEROELASTIC_MPI "Build the fluid node's MPI domain decomposition when MPI is found" ON)
set(AEROELASTIC_HAVE_MPI OFF)
if(AEROELASTIC_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(AEROELASTIC_HAVE_MPI ON)
    # /usr/bin, not /bin (Debian's merged /usr): Open MPI takes the prefix from the path it is
    # started by and refuses "/" ("a prefix that only contained slashes").
    find_program(AEROELASTIC_MPIEXEC NAMES mpirun mpiexec PATHS /usr/bin NO_DEFAULT_PATH)
    find_program(AEROELASTIC_MPIEXEC NAMES mpirun mpiexec)
    # Every mpirun of the tests: shared memory and loopback only (no other interface is probed or
    # used), no remote launch agent, root allowed, more ranks than cores allowed, one thread a rank,
    # and a rank that waits in MPI yields its core (mpi_yield_when_idle: the tests' ranks share
    # the cores with each other and with the rest of the suite; Open MPI turns it on by itself only
    # when the rank count exceeds the slots it counts). scripts/mpi_lib.sh holds the same options
    # for the scripts.
    set(AEROELASTIC_MPIRUN ${AEROELASTIC_MPIEXEC} --allow-run-as-root --oversubscribe --bind-to none
        --mca pml ob1 --mca btl self,vader --mca mtl ^ofi,psm,psm2 --mca osc ^ucx
        --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo --mca plm_rsh_agent false
        --mca mpi_yield_when_idle 1 -x OMP_NUM_THREADS=1)
  else()
    message(STATUS "MPI not found: the fluid node is built without MPI (scripts/setup.sh installs libopenmpi-dev)")
  endif()
endif()

enable_testing()

# The directory of the repository, for tests that need configs/ and scripts/.
set(AEROELASTIC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(structure_node)
add_subdirectory(fluid_node)
add_subdirectory(coupler_node)
if(AEROELASTIC_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install build --prefix PREFIX: the three nodes, postprocess and run_summary (the
# launcher's last word on a run) into PREFIX/bin; the scripts, the case files, the README and the
# docs into PREFIX/share/aeroelastic-lco, where the scripts find PREFIX/bin (scripts/locate.sh).
include(GNUInstallDirs)
set(AEROELASTIC_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/aeroelastic-lco)
install(TARGETS fluid_node structure_node coupler_node postprocess run_summary RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scripts/ DESTINATION ${AEROELASTIC_SHARE_DIR}/scripts USE_SOURCE_PERMISSIONS)
install(DIRECTORY configs/ DESTINATION ${AEROELASTIC_SHARE_DIR}/configs)
install(DIRECTORY docs/ DESTINATION ${AEROELASTIC_SHARE_DIR}/docs)
install(FILES README.md DESTINATION ${AEROELASTIC_SHARE_DIR})
