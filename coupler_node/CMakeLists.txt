# coupler_node: the coupler_core library (core/: mapping, acceleration, convergence, analysis;
# no DDS, no config, no files), the coupler_loop library (loop/: the time-step loop with solver
# callbacks, the run-folder outputs, summary.json; no DDS), the executable (main.cpp dispatch,
# bus.cpp transport check, coupled_bus.cpp the coupling loop on DDS) and the postprocess tool.
add_subdirectory(core)

add_library(coupler_loop
  loop/coupling_loop.cpp
  loop/coupler_checkpoint.cpp
  loop/continuation.cpp
  loop/loop_config.cpp
  loop/run_outputs.cpp
  loop/step_timing.cpp
  loop/timing_outputs.cpp
  loop/progress_meter.cpp
  postprocess/history_csv.cpp
  postprocess/response_report.cpp)
target_link_libraries(coupler_loop PUBLIC coupler_core aero_common)

# scripts/postprocess.sh RUN_DIR runs this on RUN_DIR/history.csv.
add_executable(postprocess postprocess/postprocess_main.cpp)
target_link_libraries(postprocess PRIVATE coupler_loop)

# scripts/launch_lib.sh: the run's final state in summary.json, its outcome line and exit code.
add_executable(run_summary loop/run_summary_main.cpp)
target_link_libraries(run_summary PRIVATE coupler_loop)

add_executable(coupler_node main.cpp bus.cpp coupled_bus.cpp)
target_link_libraries(coupler_node PRIVATE aero_common coupler_loop aero_transport)
