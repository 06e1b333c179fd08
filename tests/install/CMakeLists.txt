# cmake --install into a temporary prefix, then the installed scripts with the installed
# executables (no build tree, no AEROELASTIC_BIN): a short coupled run of the installed default
# case and the post-processing of a synthetic history (label integration).
add_test(NAME install.InstalledScriptsRunTheInstalledExecutables
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install.InstalledScriptsRunTheInstalledExecutables PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600})
