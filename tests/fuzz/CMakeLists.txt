# The bad-input corpus (README.md here): every case fed to the node that reads it, each must end
# with a non-zero exit and one clear line (run_corpus.sh). libFuzzer targets: fuzz_targets/,
# built with clang by scripts/fuzz.sh (a `long` test).
add_executable(make_fuzz_grids make_fuzz_grids.cpp)
target_link_libraries(make_fuzz_grids PRIVATE fluid_case)
add_executable(make_fuzz_checkpoints make_fuzz_checkpoints.cpp)
target_link_libraries(make_fuzz_checkpoints PRIVATE fluid_case fluid_io)
# The valid 3 x 3 x 3 checkpoint seeds of fuzz_checkpoint (scripts/fuzz.sh writes them first).
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE fluid_io)

add_test(NAME bad_input_corpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set_tests_properties(bad_input_corpus PROPERTIES LABELS "integration" TIMEOUT ${AERO_TIMEOUT_900} RUN_SERIAL TRUE)

# The test builds its clang tree first (the readers' libraries, fluid_core and structure_core with
# ASan, UBSan and coverage): 30 min on the 2 shared cores of the development machine at load 12,
# then 4 x 60 s of fuzzing. The timeout covers both.
add_test(NAME libfuzzer_targets
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --seconds 60 --build-dir ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(libfuzzer_targets PROPERTIES LABELS "long" TIMEOUT ${AERO_TIMEOUT_3600} SKIP_RETURN_CODE 77)

# libFuzzer targets (clang only: cmake -DCMAKE_CXX_COMPILER=clang++ -DAEROELASTIC_FUZZ=ON, as
# scripts/fuzz.sh does); each links the library of the reader it drives, built instrumented.
if(AEROELASTIC_FUZZ)
  foreach(_t IN ITEMS toml msh plot3d checkpoint)
    add_executable(fuzz_${_t} fuzz_targets/fuzz_${_t}.cpp)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_toml PRIVATE aero_common)
  target_link_libraries(fuzz_msh PRIVATE structure_io)
  target_link_libraries(fuzz_plot3d PRIVATE fluid_io)
  target_link_libraries(fuzz_checkpoint PRIVATE fluid_io fluid_core)
endif()
