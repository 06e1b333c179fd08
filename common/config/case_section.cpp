#include "config/case_section.hpp"

#include <cctype>
#include <cmath>

#include "units.hpp"

namespace aero::config {

double CaseSection::speed_of_sound_m_s() const { return std::sqrt(gamma * gas_constant * static_temperature_k); }
double CaseSection::velocity_m_s() const { return mach * speed_of_sound_m_s(); }
double CaseSection::static_pressure_pa() const { return dynamic_pressure_pa / (0.5 * gamma * mach * mach); }
double CaseSection::density_kg_m3() const { return static_pressure_pa() / (gas_constant * static_temperature_k); }

std::string run_folder_name(const std::string& name) {
  std::string out;
  for (const char ch : name.substr(0, kMaxCaseNameLength)) {
    const bool safe = std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
    out += safe ? ch : '_';
  }
  if (out.empty()) return "run";
  if (out[0] == '.') out[0] = '_';  // never ".", ".." or a hidden folder
  return out;
}

CaseSection read_case_section(SectionReader& r) {
  CaseSection c;
  c.name = r.require_string("name");
  // The name labels the run (folder, DDS run id): printable and of a length a folder name and a
  // DDS partition take (run folders are made from it with run_folder_name()).
  if (c.name.empty() || c.name.size() > kMaxCaseNameLength)
    throw ConfigError(r.where("name") + ": the case name has " + std::to_string(c.name.size()) +
                      " characters: give 1 to " + std::to_string(kMaxCaseNameLength));
  for (const char ch : c.name)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw ConfigError(r.where("name") + ": the case name contains a control character (a line break or tab): "
                        "give a name on one line");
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

  // The compressible scheme has no low-Mach preconditioning: below M = 0.05 the acoustic speed is
  // over 20 times the flow speed, and such solvers lose accuracy as M -> 0 (Volpe 1993; Guillard &
  // Viozat 1999), so a smaller Mach number is refused rather than run.
  c.mach = r.get_double("mach", c.mach, Range{0.05, 10.0, false, true});
  // A perfect gas with constant gamma: from near absolute zero to well above where air
  // dissociates; the bounds only keep the speed of sound finite and nonzero.
  c.static_temperature_k = r.get_double("static_temperature_k", c.static_temperature_k, Range::closed(1.0, 1e4));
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
  // Each input finite does not make the derived free stream finite (q = 1e300 Pa at M = 0.05).
  const double p_inf = c.static_pressure_pa(), rho_inf = c.density_kg_m3(), u_inf = c.velocity_m_s();
  if (!(std::isfinite(p_inf) && p_inf > 0.0 && std::isfinite(rho_inf) && rho_inf > 0.0 && std::isfinite(u_inf) && u_inf > 0.0))
    throw ConfigError(r.where(has_pa ? "dynamic_pressure_pa" : "dynamic_pressure_psi") + ": the free stream it gives is not "
                      "finite (static pressure " + std::to_string(p_inf) + " Pa, density " + std::to_string(rho_inf) +
                      " kg/m^3, velocity " + std::to_string(u_inf) + " m/s): give a dynamic pressure of a real flow");
  return c;
}

}  // namespace aero::config
