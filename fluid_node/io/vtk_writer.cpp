#include "fluid_node/io/vtk_writer.hpp"

#include <iomanip>
#include <stdexcept>

#include "common/io/atomic_file.hpp"

namespace aero::fluid::io {

void write_vts(const std::string& path, const std::array<int, 3>& n, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields) {
  const std::size_t np = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  if (xyz.size() != 3 * np) throw std::invalid_argument("write_vts: coordinate count does not match the sizes");
  for (const auto& f : fields)
    if (f.data.size() != static_cast<std::size_t>(f.ncomp) * np)
      throw std::invalid_argument("write_vts: field '" + f.name + "' has the wrong size");
  ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
    const std::string ext = "0 " + std::to_string(n[0] - 1) + " 0 " + std::to_string(n[1] - 1) + " 0 " + std::to_string(n[2] - 1);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<StructuredGrid WholeExtent=\"" << ext << "\">\n<Piece Extent=\"" << ext << "\">\n<PointData>\n";
    o << std::setprecision(9);
    for (const auto& f : fields) {
      o << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.ncomp << "\" format=\"ascii\">\n";
      for (std::size_t q = 0; q < f.data.size(); ++q) o << f.data[q] << ((q + 1) % 9 == 0 ? '\n' : ' ');
      o << "\n</DataArray>\n";
    }
    o << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t q = 0; q < xyz.size(); ++q) o << xyz[q] << ((q + 1) % 9 == 0 ? '\n' : ' ');
    o << "\n</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n";
  });
}

}  // namespace aero::fluid::io
