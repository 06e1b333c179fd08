# Tests of common/: configuration, geometry, command line, files (io/).
add_executable(common_tests test_config.cpp test_config_doc.cpp test_restart_record.cpp test_wing_planform.cpp test_node_args.cpp test_io.cpp test_assert.cpp)
target_link_libraries(common_tests PRIVATE aero_common GTest::gtest_main)
target_compile_definitions(common_tests PRIVATE AEROELASTIC_SOURCE_DIR="${AEROELASTIC_SOURCE_DIR}")
gtest_discover_tests(common_tests PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT ${AERO_DISCOVERY_TIMEOUT})

# docs/configuration.md's generated key tables are the ones the keys declare (a stale table fails).
add_test(NAME ConfigurationDocIsGenerated COMMAND config_doc --check ${PROJECT_SOURCE_DIR}/docs/configuration.md)
set_tests_properties(ConfigurationDocIsGenerated PROPERTIES LABELS unit TIMEOUT ${AERO_TIMEOUT_30})

# The project's headers are included by their path from the repository root (CMakeLists.txt).
add_test(NAME IncludesAreFromTheRepositoryRoot COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/include_root.py --check)
set_tests_properties(IncludesAreFromTheRepositoryRoot PROPERTIES LABELS unit TIMEOUT ${AERO_TIMEOUT_60})
