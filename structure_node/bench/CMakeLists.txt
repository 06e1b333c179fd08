# Benchmarks of structure_core (Google Benchmark; not tests). Run on one core:
#   OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 build/bin/bench_structure
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE structure_core benchmark::benchmark)
