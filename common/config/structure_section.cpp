#include "config/structure_section.hpp"

namespace aero::config {

StructureSection read_structure_section(SectionReader& r) {
  StructureSection s;
  s.model = r.get_choice("model", s.model, {"corotational", "von-karman", "linear"});
  return s;
}

}  // namespace aero::config
