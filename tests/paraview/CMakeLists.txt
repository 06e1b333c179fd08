# The run folder's VTK output opened as ParaView opens it: a short coupled run of the coarse
# case with VTK output, then pvpython (offscreen, under xvfb-run) loads flow.pvd, wing.pvd and
# structure_modes.vtu, checks the fields and renders one PNG (label long; skipped where
# ParaView is not installed: scripts/setup.sh --paraview).
add_test(NAME ParaView.SnapshotOfAShortRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh $<TARGET_FILE_DIR:coupler_node> ${PROJECT_SOURCE_DIR})
set_tests_properties(ParaView.SnapshotOfAShortRun PROPERTIES LABELS long TIMEOUT ${AERO_TIMEOUT_900} SKIP_RETURN_CODE 77)
