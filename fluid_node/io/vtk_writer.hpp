#pragma once
// VTK XML StructuredGrid (.vts, ASCII) of the flow for ParaView: coordinates [m] and point data.
#include <string>
#include <utility>
#include <vector>

#include <array>

namespace aero::fluid::io {

struct VtsField {
  std::string name;
  int ncomp = 1;             ///< 1 scalar, 3 vector
  std::vector<double> data;  ///< ncomp per node, node index i + ni (j + nj k)
};

/// Writes atomically. Throws std::runtime_error.
void write_vts(const std::string& path, const std::array<int, 3>& n, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields);

}  // namespace aero::fluid::io
