#include "config/case_section.hpp"

#include <cmath>

#include "units.hpp"

namespace aero::config {

double CaseSection::speed_of_sound_m_s() const { return std::sqrt(gamma * gas_constant * static_temperature_k); }
double CaseSection::velocity_m_s() const { return mach * speed_of_sound_m_s(); }
double CaseSection::static_pressure_pa() const { return dynamic_pressure_pa / (0.5 * gamma * mach * mach); }
double CaseSection::density_kg_m3() const { return static_pressure_pa() / (gas_constant * static_temperature_k); }

CaseSection read_case_section(SectionReader& r) {
  CaseSection c;
  c.name = r.require_string("name");
  auto& p = c.planform;
  p.root_chord_m = r.get_double("root_chord_m", p.root_chord_m, Range::positive());
  p.semispan_m = r.get_double("semispan_m", p.semispan_m, Range::positive());
  p.le_sweep_deg = r.get_double("le_sweep_deg", p.le_sweep_deg, Range::open(-89.0, 89.0));
  p.te_sweep_deg = r.get_double("te_sweep_deg", p.te_sweep_deg, Range::open(-89.0, 89.0));
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(r.where("semispan_m") + ": " + e.what());
  }
  auto& s = c.surface;
  s.n_chord = static_cast<int>(r.get_int("surface_points_chord", s.n_chord, Range::closed(2, 10000)));
  s.n_span = static_cast<int>(r.get_int("surface_points_span", s.n_span, Range::closed(2, 10000)));
  s.chord_clustering = r.get_double("chord_clustering", s.chord_clustering, Range::closed(0.0, 1.0));
  s.span_clustering = r.get_double("span_clustering", s.span_clustering, Range::closed(0.0, 1.0));

  c.mach = r.get_double("mach", c.mach, Range::open(0.0, 10.0));
  c.static_temperature_k = r.get_double("static_temperature_k", c.static_temperature_k, Range::positive());
  c.alpha_deg = r.get_double("alpha_deg", c.alpha_deg, Range::closed(-30.0, 30.0));
  c.gamma = r.get_double("gamma", c.gamma, Range::open(1.0, 2.0));
  c.gas_constant = r.get_double("gas_constant", c.gas_constant, Range::positive());

  // The dynamic pressure may be given in Pa or, as in the paper, in psi: exactly one of them.
  const bool has_pa = r.has("dynamic_pressure_pa");
  const bool has_psi = r.has("dynamic_pressure_psi");
  if (has_pa == has_psi)
    throw ConfigError(r.where(has_pa ? "dynamic_pressure_psi" : "dynamic_pressure_pa") +
                      ": give exactly one of dynamic_pressure_pa [Pa] or dynamic_pressure_psi [psi]");
  if (has_pa) {
    c.dynamic_pressure_pa = r.require_double("dynamic_pressure_pa", Range::positive());
  } else {
    c.dynamic_pressure_pa = units::pa_per_psi * r.require_double("dynamic_pressure_psi", Range::positive());
  }
  c.dds_domain = static_cast<int>(r.get_int("dds_domain", c.dds_domain, Range::closed(0, 230)));
  return c;
}

}  // namespace aero::config
