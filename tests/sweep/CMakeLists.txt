# scripts/flutter_sweep.sh --table-only on synthetic run folders (label integration): the table
# from each run's response.csv, the onset by interpolation of the linear-part growth rates, the
# plots.
add_test(NAME sweep.TableOnsetAndPlotsFromSyntheticRuns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_table.sh $<TARGET_FILE_DIR:postprocess> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.TableOnsetAndPlotsFromSyntheticRuns PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120})

# scripts/lco_study.sh resumes a study from its folder (label integration, about a minute): a
# driver stopped by SIGTERM, a run continued from its checkpoint, a run of a lost machine
# continued exactly, another plan and a second driver refused.
add_test(NAME sweep.StudyResumesFromItsFolder
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_lco_study.sh $<TARGET_FILE_DIR:coupler_node> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.StudyResumesFromItsFolder PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600})

# scripts/lco_study.sh retries a point whose run a restart can cure (a killed node), from its
# newest checkpoint, at most --retries times over all calls, and not a failed solution (label
# integration; the analytic stand-ins behind the node names, about a minute).
add_test(NAME sweep.StudyRetriesAPointARestartCanCure
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_lco_study_retry.sh $<TARGET_FILE_DIR:coupler_node>
          $<TARGET_FILE:coupler_bus_standin> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.StudyRetriesAPointARestartCanCure PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_600})

# scripts/lco_figures.py (label integration, a few seconds): the two-grid Richardson estimate and
# GCI of a synthetic points table against the hand-computed values, the figures of the committed
# docs/data/lco_points.csv, bad tables refused.
add_test(NAME sweep.LcoFiguresAndGridConvergenceTable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_lco_figures.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.LcoFiguresAndGridConvergenceTable PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_120})
