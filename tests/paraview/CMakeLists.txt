# The run folder's VTK output opened as ParaView opens it: a short coupled run of the coarse
# case with VTK output, then pvpython (offscreen, under xvfb-run) loads flow.pvd, wing.pvd and
# structure_modes.vtu, checks the fields and renders one PNG (label long; skipped where
# ParaView is not installed: scripts/setup.sh --paraview).
add_test(NAME ParaView.SnapshotOfAShortRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview.sh $<TARGET_FILE_DIR:coupler_node> ${PROJECT_SOURCE_DIR})
set_tests_properties(ParaView.SnapshotOfAShortRun PROPERTIES LABELS long TIMEOUT ${AERO_TIMEOUT_900} SKIP_RETURN_CODE 77)

# scripts/flow_field.py (pictures of the flow at the top of the upstroke and of the downstroke)
# and scripts/wing_strains.py on a tiny run folder, the small case at rest in the uniform stream:
# the pictures are written and the C_p computed from the resolved configuration's free stream is
# zero; with MPI also from the .pvts of the fluid on 2 ranks (label integration, 10 minutes with
# the 2-rank part at a load of 12; skipped where ParaView is not installed).
add_test(NAME ParaView.FlowFieldPicturesOfATinyRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_flow_field.sh $<TARGET_FILE_DIR:coupler_node> ${PROJECT_SOURCE_DIR}
          $<IF:$<BOOL:${AEROELASTIC_HAVE_MPI}>,ON,OFF>)
set_tests_properties(ParaView.FlowFieldPicturesOfATinyRun PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_1200} SKIP_RETURN_CODE 77)
