#pragma once
#include "config/config_reader.hpp"

namespace aero::config {

/// [coupler]: time stepping, subiterations and the handshake. Documented in docs/configuration.md.
struct CouplerSection {
  int steps = 10;                    ///< number of time steps [-]
  double dt_s = 1.0e-4;              ///< physical time step [s]
  int min_subiterations = 1;         ///< global subiterations per step, at least [-]
  int max_subiterations = 10;        ///< global subiterations per step, at most [-]
  double node_timeout_s = 30.0;      ///< how long the coupler waits for a node to appear or answer [s]
  double liveliness_lease_s = 3.0;   ///< DDS liveliness lease: a silent node is lost after this [s]
};

CouplerSection read_coupler_section(SectionReader& r);

}  // namespace aero::config
