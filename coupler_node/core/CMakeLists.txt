# coupler_core: the coupling numerics of the coupler node, without DDS, configuration or files.
#   mapping/       identity detection and thin-plate-spline interpolation between interface meshes
#   convergence/   the convergence test of the global subiteration
#   acceleration/  constant relaxation, Aitken, IQN-ILS (with QR filtering), the predictor
#   analysis/      response analysis of time histories (matrix pencil, LCO amplitude/frequency,
#                  the linear part of a growth)
# Headers are included as "coupler_node/core/<folder>/<file>.hpp". Documented in docs/coupling.md.
add_library(coupler_core
  mapping/interface_points.cpp
  mapping/point_buckets.cpp
  mapping/planar_frame.cpp
  mapping/identity_mapping.cpp
  mapping/thin_plate_spline.cpp
  mapping/partition_of_unity.cpp
  mapping/interface_mapping.cpp
  mapping/interface_overlap.cpp
  convergence/convergence_criterion.cpp
  acceleration/constant_relaxation.cpp
  acceleration/aitken_relaxation.cpp
  acceleration/qr_filter.cpp
  acceleration/iqn_ils.cpp
  acceleration/predictor.cpp
  analysis/matrix_pencil.cpp
  analysis/lco_estimate.cpp
  analysis/growth_window.cpp)
target_link_libraries(coupler_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# Timing of the thin-plate-spline mapping (Google Benchmark; not a test). Run:
#   build/bin/bench_tps_mapping
add_executable(bench_tps_mapping bench/bench_tps_mapping.cpp)
target_link_libraries(bench_tps_mapping PRIVATE coupler_core aero_geometry benchmark::benchmark)
