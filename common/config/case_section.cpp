#include "common/config/case_section.hpp"

#include <cctype>
#include <cmath>

#include "common/units.hpp"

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

namespace {

void read_name(SectionReader& r, CaseSection& c) {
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
}

// The dynamic pressure may be given in Pa or, as in the paper, in psi: exactly one of them.
void read_dynamic_pressure(SectionReader& r, CaseSection& c) {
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
}

}  // namespace

const KeyTable<CaseSection>& case_keys() {
  using S = CaseSection;
  // The non-dimensional steady flow depends on the geometry, Mach, alpha and gamma, not on the
  // dimensional free stream (temperature, dynamic pressure, gas constant): SteadyFlow::defines.
  constexpr SteadyFlow steady = SteadyFlow::defines;
  static const KeyTable<S> t = [] {
    KeyTable<S> k("case");
    k.custom({"name", "string", "required", "1..128 characters, one line", "",
              "case name; default run folder `runs/<name>` and default DDS run id, with every character other than "
              "`A-Z a-z 0-9 - _ .` replaced by `_` and a leading `.` by `_` (so `../../escape` gives "
              "`runs/_._.._escape`)"},
             read_name);
    k.real(
        "root_chord_m", [](S& s) -> double& { return s.planform.root_chord_m; }, Range::positive(), "m",
        "root chord (15 in, a working value: docs/references.md)", steady);
    k.real(
        "semispan_m", [](S& s) -> double& { return s.planform.semispan_m; }, Range::positive(), "m",
        "semispan (9 in, a working value: docs/references.md)", steady);
    k.real(
        "le_sweep_deg", [](S& s) -> double& { return s.planform.le_sweep_deg; }, Range::open(-89.0, 89.0), "deg",
        "leading-edge sweep", steady);
    k.real(
        "te_sweep_deg", [](S& s) -> double& { return s.planform.te_sweep_deg; }, Range::open(-89.0, 89.0), "deg",
        "trailing-edge sweep (negative: sweeps forward); the planform is checked as a whole (a positive tip chord)",
        steady);
    k.integer(
        "surface_points_chord", [](S& s) -> int& { return s.surface.n_chord; }, Range::closed(2, 10000), "-",
        "wing-surface points from LE to TE (fluid surface = matched structural mesh)", steady);
    k.integer(
        "surface_points_span", [](S& s) -> int& { return s.surface.n_span; }, Range::closed(2, 10000), "-",
        "wing-surface points from root to tip", steady);
    k.real(
        "chord_clustering", [](S& s) -> double& { return s.surface.chord_clustering; }, Range::closed(0.0, 1.0), "-",
        "0 uniform, 1 full cosine clustering at LE and TE", steady);
    k.real(
        "span_clustering", [](S& s) -> double& { return s.surface.span_clustering; }, Range::closed(0.0, 1.0), "-",
        "0 uniform, 1 full sine clustering toward the tip", steady);
    // The compressible scheme has no low-Mach preconditioning: below M = 0.05 the acoustic speed is
    // over 20 times the flow speed, and such solvers lose accuracy as M -> 0 (Volpe 1993; Guillard &
    // Viozat 1999), so a smaller Mach number is refused rather than run.
    k.real("mach", &S::mach, Range{0.05, 10.0, false, true}, "-",
           "free-stream Mach number (the scheme has no low-Mach preconditioning: below 0.05 the acoustic speed is "
           "over 20 times the flow speed)",
           steady);
    // A perfect gas with constant gamma: from near absolute zero to well above where air
    // dissociates; the bounds only keep the speed of sound finite and nonzero.
    k.real("static_temperature_k", &S::static_temperature_k, Range::closed(1.0, 1e4), "K",
           "free-stream static temperature");
    k.real("alpha_deg", &S::alpha_deg, Range::closed(-30.0, 30.0), "deg", "angle of attack", steady);
    k.real("gamma", &S::gamma, Range::open(1.0, 2.0), "-", "ratio of specific heats", steady);
    k.real("gas_constant", &S::gas_constant, Range::positive(), "J/(kg K)", "specific gas constant");
    k.custom({"dynamic_pressure_pa", "number", "", "> 0", "Pa",
              "free-stream dynamic pressure q; give this or `dynamic_pressure_psi`, not both",
              Restart::may_change_on_continuation},
             read_dynamic_pressure);
    k.custom({"dynamic_pressure_psi", "number", "", "> 0", "psi",
              "q as in the paper, converted once at input (1 psi = 6894.757 Pa); instead of `dynamic_pressure_pa`",
              Restart::may_change_on_continuation},
             [](SectionReader&, S&) {});  // read with dynamic_pressure_pa
    k.integer("dds_domain", &S::dds_domain, Range::closed(0, 230), "-", "DDS domain id (`--domain` overrides)");
    return k;
  }();
  return t;
}

CaseSection read_case_section(SectionReader& r) {
  CaseSection c;
  case_keys().read(r, c);
  try {
    c.planform.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(r.where("semispan_m") + ": " + e.what());
  }
  // Each input finite does not make the derived free stream finite (q = 1e300 Pa at M = 0.05).
  const bool has_pa = r.has("dynamic_pressure_pa");
  const double p_inf = c.static_pressure_pa(), rho_inf = c.density_kg_m3(), u_inf = c.velocity_m_s();
  if (!(std::isfinite(p_inf) && p_inf > 0.0 && std::isfinite(rho_inf) && rho_inf > 0.0 && std::isfinite(u_inf) && u_inf > 0.0))
    throw ConfigError(r.where(has_pa ? "dynamic_pressure_pa" : "dynamic_pressure_psi") + ": the free stream it gives is not "
                                                                                         "finite (static pressure " +
                      std::to_string(p_inf) + " Pa, density " + std::to_string(rho_inf) +
                      " kg/m^3, velocity " + std::to_string(u_inf) + " m/s): give a dynamic pressure of a real flow");
  return c;
}

}  // namespace aero::config
