# scripts/flutter_sweep.sh --table-only on synthetic run folders (label integration): the table
# from each run's response.csv, the onset by interpolation of the linear-part growth rates, the
# plots.
if(TARGET postprocess)
  add_test(NAME sweep.TableOnsetAndPlotsFromSyntheticRuns
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_table.sh $<TARGET_FILE_DIR:postprocess> ${PROJECT_SOURCE_DIR})
  set_tests_properties(sweep.TableOnsetAndPlotsFromSyntheticRuns PROPERTIES LABELS integration TIMEOUT 120)
endif()
