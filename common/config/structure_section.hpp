#pragma once
#include <string>

#include "config/config_reader.hpp"

namespace aero::config {

/// [structure]: the structure node's settings. Documented key by key in docs/configuration.md.
struct StructureSection {
  std::string model = "corotational";  ///< corotational | von-karman | linear
};

StructureSection read_structure_section(SectionReader& r);

}  // namespace aero::config
