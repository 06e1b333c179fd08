#include "config/structure_section.hpp"

namespace aero::config {

StructureSection read_structure_section(SectionReader& r) {
  StructureSection s;
  s.model = r.get_choice("model", s.model, {"corotational", "von-karman", "linear"});
  s.youngs_modulus_pa = r.get_double("youngs_modulus_pa", s.youngs_modulus_pa, Range::positive());
  s.poisson_ratio = r.get_double("poisson_ratio", s.poisson_ratio, Range::open(-1.0, 0.5));
  s.thickness_m = r.get_double("thickness_m", s.thickness_m, Range::positive());
  s.density_kg_m3 = r.get_double("density_kg_m3", s.density_kg_m3, Range::positive());
  s.drilling_stiffness_factor =
      r.get_double("drilling_stiffness_factor", s.drilling_stiffness_factor, Range{0.0, 1.0, true, false});
  s.mass_matrix = r.get_choice("mass_matrix", s.mass_matrix, {"consistent", "lumped"});
  s.mesh = r.get_choice("mesh", s.mesh, {"matched", "gmsh", "file"});
  s.mesh_target_elements = static_cast<int>(r.get_int("mesh_target_elements", s.mesh_target_elements, Range::closed(4, 1e6)));
  s.mesh_file = r.get_string("mesh_file", s.mesh_file);
  if (s.mesh == "file" && s.mesh_file.empty())
    throw ConfigError(r.where("mesh_file") + ": mesh = \"file\" needs mesh_file = \"PATH.msh\" (a Gmsh MSH 4.1 ASCII file)");
  return s;
}

}  // namespace aero::config
