# aero_geometry: planform and the shared wing-surface point distribution (no I/O).
add_library(aero_geometry geometry/wing_planform.cpp)

# aero_error: the one error type with its exit codes, debug assertions, the stop signals.
add_library(aero_error error/stop_signal.cpp)

# aero_io: files written safely (atomic write with fsync), the checksummed record-file format of
# every checkpoint and steady-start file, the restart truncation of per-step text files, the JSON
# files (nlohmann/json).
find_package(nlohmann_json 3 REQUIRED)
add_library(aero_io io/atomic_file.cpp io/crc32.cpp io/json_file.cpp io/line_file.cpp io/record_file.cpp io/step_lines.cpp)
target_link_libraries(aero_io PUBLIC aero_error nlohmann_json::nlohmann_json)

# aero_common: configuration (TOML case files), errors, logging, the nodes' timing records, the
# command line and the ParaView collection files of the VTK time series, used by the node mains.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
add_library(aero_common
  config/config_reader.cpp
  config/case_config.cpp
  config/restart_record.cpp
  config/case_section.cpp
  config/fluid_section.cpp
  config/structure_section.cpp
  config/coupler_section.cpp
  config/key_table.cpp
  config/config_doc.cpp
  log/log.cpp
  timing/timing_record.cpp
  cli/command_line.cpp
  cli/node_main.cpp
  vtk/pvd_collection.cpp)
# CLI11 is public: the tools' mains (postprocess, run_summary) declare their options with it
# (cli/command_line.hpp).
target_link_libraries(aero_common PUBLIC aero_geometry aero_io tomlplusplus::tomlplusplus CLI11::CLI11)

# config_doc: docs/configuration.md's key tables from the keys' declarations (config/config_doc.hpp).
add_executable(config_doc config/config_doc_main.cpp)
target_link_libraries(config_doc PRIVATE aero_common)
