# Every folder under tests/ is a test group with its CMakeLists.txt (unit, verification,
# integration), except the data folders named here; a folder without one is a configure error,
# not a silently absent group. Labels: unit (fast, default), verification (physics checks; fast
# ones run by default), integration (real processes over DDS), long (excluded from the default run).
# Test executables are named <what>_tests (fluid_unit_tests, common_tests, ...).
set(_data_folders sanitizers)  # tests/sanitizers: the LeakSanitizer suppressions
include(GoogleTest)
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
