#pragma once
#include <string>

#include "common/config/config_reader.hpp"
#include "common/config/key_table.hpp"

namespace aero::config {

/// [coupler]: time stepping, the coupling scheme (mapping, predictor, convergence, acceleration),
/// outputs, and the handshake. The values below are the defaults; every key is declared once, with
/// its range, unit, documentation and restart rule, in coupler_keys() (coupler_section.cpp), the
/// source of its table in docs/configuration.md. The mathematics: docs/coupling.md.
struct CouplerSection {
  // --- time stepping and the bus mode
  std::string mode = "coupled";
  int steps = 10;
  double dt_s = 1.0e-4;
  // --- global subiterations (docs/coupling.md section 2)
  int min_subiterations = 1;
  int max_subiterations = 10;
  double relative_tolerance = 1.0e-4;
  double absolute_tolerance_m = 1.0e-9;
  std::string on_max_subiterations = "continue";
  // --- acceleration and predictor (docs/coupling.md section 3)
  std::string acceleration = "aitken";  // docs/results.md "Coupling acceleration on the real case"
  double relaxation = 0.5;
  double aitken_max_relaxation = 10.0;
  int iqn_reuse_steps = 2;
  double iqn_filter_epsilon = 1.0e-6;
  int iqn_max_columns = 100;
  int predictor_order = 1;
  // --- mapping (docs/coupling.md section 1)
  std::string mapping = "automatic";
  int pu_points_per_patch = 40;
  double coincidence_tolerance_m = 1.0e-8;
  // --- outputs
  int checkpoint_interval = 0;
  int restart_step = 0;         ///< not part of the configuration hash
  std::string continued_from;   ///< a continuation: the run folder it started from ("" none)
  int continued_from_step = 0;  ///< ... and the step of it (0 none)
  int progress_interval = 1;
  bool iterations_log = true;
  int history_flush_interval = 1;
  // --- handshake
  double node_timeout_s = 30.0;
  double liveliness_lease_s = 3.0;
};

/// The keys of [coupler], each declared once (config/key_table.hpp).
const KeyTable<CouplerSection>& coupler_keys();

CouplerSection read_coupler_section(SectionReader& r);

}  // namespace aero::config
