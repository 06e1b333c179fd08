# The scripts' own logic on synthetic run folders (label integration; no solver run):
# scripts/bench_coupled.sh --table reads summary.json with a JSON parser and averages timing.csv.
add_test(NAME scripts.BenchCoupledTableFromASyntheticRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_table.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.BenchCoupledTableFromASyntheticRun PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_60})

# scripts/wing_strains.py: the largest membrane, bending and face strains, their step and place,
# on a synthetic run folder of two elements whose maxima are known by hand.
add_test(NAME scripts.WingStrainsOfASyntheticRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_wing_strains.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.WingStrainsOfASyntheticRun PROPERTIES LABELS integration TIMEOUT ${AERO_TIMEOUT_60})
