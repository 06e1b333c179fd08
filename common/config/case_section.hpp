#pragma once
#include <string>

#include "common/config/config_reader.hpp"
#include "common/config/key_table.hpp"
#include "common/geometry/wing_planform.hpp"

namespace aero::config {

/// [case]: what is shared by every node: the wing planform, the wing-surface point distribution
/// and the free stream. The values below (and those of the planform and surface structs) are the
/// defaults; every key is declared once, with its range, unit and documentation, in case_keys()
/// (case_section.cpp), the source of its table in docs/configuration.md.
struct CaseSection {
  std::string name;                         ///< case name (used in run folder names)
  geometry::CroppedDeltaPlanform planform;  ///< [m], [deg]
  geometry::SurfaceDistribution surface;    ///< wing-surface points (fluid grid = matched mesh)
  double mach = 0.87;                       ///< free-stream Mach number [-]
  double static_temperature_k = 270.0;      ///< free-stream static temperature [K]
  double dynamic_pressure_pa = 0.0;         ///< free-stream dynamic pressure q [Pa]
  double alpha_deg = 0.0;                   ///< angle of attack [deg]
  double gamma = 1.4;                       ///< ratio of specific heats [-]
  double gas_constant = 287.05;             ///< specific gas constant R [J/(kg K)]
  int dds_domain = 0;                       ///< DDS domain id (a run may override it)

  [[nodiscard]] double speed_of_sound_m_s() const;  ///< a = sqrt(gamma R T) [m/s]
  [[nodiscard]] double velocity_m_s() const;        ///< U = M a [m/s]
  [[nodiscard]] double static_pressure_pa() const;  ///< p = q / (gamma/2 M^2) [Pa]
  [[nodiscard]] double density_kg_m3() const;       ///< rho = p / (R T) [kg/m^3]
};

/// The longest [case] name [characters]; run folders and DDS run ids are made from it.
inline constexpr std::size_t kMaxCaseNameLength = 128;

/// `name` as one safe folder-name component: every character other than A-Z a-z 0-9 - _ . becomes
/// '_' (so no '/', no ".." and no spaces), a leading '.' becomes '_', at most kMaxCaseNameLength.
std::string run_folder_name(const std::string& name);

/// The keys of [case], each declared once (config/key_table.hpp).
const KeyTable<CaseSection>& case_keys();

CaseSection read_case_section(SectionReader& r);

}  // namespace aero::config
