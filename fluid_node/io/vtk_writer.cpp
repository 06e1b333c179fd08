#include "fluid_node/io/vtk_writer.hpp"

#include <iomanip>
#include <stdexcept>

#include "common/io/atomic_file.hpp"

namespace aero::fluid::io {
namespace {

std::string extent_text(const VtkExtent& e) {
  std::string s = std::to_string(e[0]);
  for (std::size_t c = 1; c < e.size(); ++c) {
    s += ' ';
    s += std::to_string(e[c]);
  }
  return s;
}

std::size_t extent_points(const VtkExtent& e) {
  std::size_t np = 1;
  for (std::size_t d = 0; d < 3; ++d) {
    if (e[2 * d + 1] < e[2 * d]) return 0;
    np *= static_cast<std::size_t>(e[2 * d + 1] - e[2 * d] + 1);
  }
  return np;
}

}  // namespace

VtkExtent whole_extent(const std::array<int, 3>& n) { return {0, n[0] - 1, 0, n[1] - 1, 0, n[2] - 1}; }

void write_vts(const std::string& path, const std::array<int, 3>& n, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields) {
  write_vts(path, whole_extent(n), whole_extent(n), xyz, fields);
}

void write_vts(const std::string& path, const VtkExtent& whole, const VtkExtent& piece, const std::vector<double>& xyz,
               const std::vector<VtsField>& fields) {
  const std::size_t np = extent_points(piece);
  if (np == 0) throw std::invalid_argument("write_vts: empty piece extent " + extent_text(piece));
  if (xyz.size() != 3 * np) throw std::invalid_argument("write_vts: coordinate count does not match the sizes");
  for (const auto& f : fields)
    if (f.data.size() != static_cast<std::size_t>(f.ncomp) * np)
      throw std::invalid_argument("write_vts: field '" + f.name + "' has the wrong size");
  ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<StructuredGrid WholeExtent=\"" << extent_text(whole) << "\">\n<Piece Extent=\"" << extent_text(piece)
      << "\">\n<PointData>\n";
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

void write_pvts(const std::string& path, const VtkExtent& whole, const std::vector<VtsField>& fields,
                const std::vector<PvtsPiece>& pieces) {
  if (pieces.empty()) throw std::invalid_argument("write_pvts: no pieces");
  ::aero::io::write_file_atomic(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PStructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PStructuredGrid WholeExtent=\"" << extent_text(whole) << "\" GhostLevel=\"0\">\n<PPointData>\n";
    for (const auto& f : fields)
      o << "<PDataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.ncomp << "\"/>\n";
    o << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n";
    for (const auto& p : pieces) o << "<Piece Extent=\"" << extent_text(p.extent) << "\" Source=\"" << p.source << "\"/>\n";
    o << "</PStructuredGrid>\n</VTKFile>\n";
  });
}

}  // namespace aero::fluid::io
