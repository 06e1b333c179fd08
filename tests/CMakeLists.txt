# Every folder under tests/ is a test group with its CMakeLists.txt (unit, verification,
# integration), except the data folders named here; a folder without one is a configure error,
# not a silently absent group. Labels: unit (fast, default), verification (physics checks; fast
# ones run by default), integration (real processes over DDS), long (excluded from the default run).
# Test executables are named <what>_tests (fluid_unit_tests, common_tests, ...).
set(_data_folders sanitizers)  # tests/sanitizers: the LeakSanitizer suppressions
include(GoogleTest)
# Test timeouts [s]: every TIMEOUT below is written ${AERO_TIMEOUT_<s>}, s seconds in the default
# build and ten times s in the sanitizer build (AEROELASTIC_SANITIZE: -O1 with ASan + UBSan checks
# runs the numerics 10-30 times slower; measured on the shared 2 cores: the fluid unit tests 273 s
# against 15 s, a structure-node bus test past 60 s against 10 s). scripts/sanitize.sh scales the
# default timeout of the tests without one the same way.
if(AEROELASTIC_SANITIZE)
  set(_timeout_factor 10)
else()
  set(_timeout_factor 1)
endif()
foreach(_s IN ITEMS 30 60 120 180 300 400 600 900 1200 1800 3600)
  math(EXPR AERO_TIMEOUT_${_s} "${_s} * ${_timeout_factor}")
endforeach()
# gtest_discover_tests lists an executable's tests by running it once after the link, at most
# GoogleTest's 5 s; under the sanitizers at load 13 two_hosts_tests took longer and the build
# failed. Every call passes DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT} (5 s, ten times that in the
# sanitizer build) or ${AERO_TIMEOUT_60}.
math(EXPR AERO_DISCOVERY_TIMEOUT "5 * ${_timeout_factor}")
# The same factor inside the tests that start node processes (tests/integration/process.hpp,
# kSlowdown): how long they wait for a process and the node timeout they give it. Linked by every
# target that includes process.hpp.
add_library(aero_test_slowdown INTERFACE)
if(AEROELASTIC_SANITIZE)
  target_compile_definitions(aero_test_slowdown INTERFACE AERO_TEST_SLOWDOWN=${_timeout_factor})
endif()
file(GLOB _test_groups LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _test_groups)
foreach(_g IN LISTS _test_groups)
  get_filename_component(_name ${_g} NAME)
  if(NOT IS_DIRECTORY ${_g} OR _name IN_LIST _data_folders)
    continue()
  endif()
  if(NOT EXISTS ${_g}/CMakeLists.txt)
    message(FATAL_ERROR "tests/${_name} has no CMakeLists.txt: give it one, or name it in _data_folders "
                        "(tests/CMakeLists.txt) if it holds no tests")
  endif()
  add_subdirectory(${_g})
endforeach()
