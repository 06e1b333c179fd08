# Every folder under tests/ with a CMakeLists.txt is a test group (unit, verification, integration).
# Labels: unit (fast, default), verification (physics checks; fast ones run by default),
# integration (real processes over DDS), long (excluded from the default run).
include(GoogleTest)
file(GLOB _test_groups LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _test_groups)
foreach(_g IN LISTS _test_groups)
  if(IS_DIRECTORY ${_g} AND EXISTS ${_g}/CMakeLists.txt)
    add_subdirectory(${_g})
  endif()
endforeach()
