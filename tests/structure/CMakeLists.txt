# Structure node tests: element identities and patch tests (unit), published benchmarks
# (verification), the command line (integration).
add_executable(structure_unit_tests test_material.cpp test_element.cpp test_mesh.cpp)
target_link_libraries(structure_unit_tests PRIVATE structure_core GTest::gtest_main)
gtest_discover_tests(structure_unit_tests PROPERTIES LABELS unit)

add_executable(structure_verification_tests test_plate_modes.cpp test_statics.cpp)
target_link_libraries(structure_verification_tests PRIVATE structure_core GTest::gtest_main)
gtest_discover_tests(structure_verification_tests PROPERTIES LABELS verification)
