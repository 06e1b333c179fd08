// libFuzzer target: the Gmsh .msh 4.1 reader (structure_node/io/msh_reader.hpp). The reader
// answers bad input with std::runtime_error (or std::invalid_argument from the mesh's own
// validation); anything else (std::bad_alloc, std::length_error, a crash) is a finding.
#include <sstream>
#include <stdexcept>
#include <string>

#include "structure_node/io/msh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)aero::structure::io::read_msh(in, "fuzz.msh");
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
