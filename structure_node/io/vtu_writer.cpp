#include "structure_node/io/vtu_writer.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.hpp"

namespace aero::structure::io {

std::vector<VtuField> displacement_fields(const std::string& prefix, const Eigen::VectorXd& u) {
  const Eigen::Index n = u.size() / 6;
  VtuField d{prefix + "displacement", 3, {}}, r{prefix + "rotation", 3, {}};
  d.values.reserve(3 * n);
  r.values.reserve(3 * n);
  for (Eigen::Index v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      d.values.push_back(u(6 * v + k));
      r.values.push_back(u(6 * v + 3 + k));
    }
  return {d, r};
}

namespace {
void write_array(std::ostringstream& o, const VtuField& f, std::size_t count, const std::string& where) {
  if (f.values.size() != count * static_cast<std::size_t>(f.components))
    throw std::runtime_error("VTK output: " + where + " field '" + f.name + "' has " + std::to_string(f.values.size()) +
                             " values, expected " + std::to_string(count * f.components));
  o << "        <DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.components
    << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < f.values.size(); ++k) o << f.values[k] << ((k + 1) % 6 == 0 ? '\n' : ' ');
  o << "\n        </DataArray>\n";
}
}  // namespace

void write_vtu(const std::string& path, const ShellMesh& mesh, const std::vector<VtuField>& point_data,
               const std::vector<VtuField>& cell_data) {
  std::ostringstream o;
  o << std::setprecision(10);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << mesh.n_nodes() << "\" NumberOfCells=\"" << mesh.n_elements()
    << "\">\n";
  o << "      <PointData>\n";
  for (const auto& f : point_data) write_array(o, f, mesh.n_nodes(), "point");
  o << "      </PointData>\n      <CellData>\n";
  for (const auto& f : cell_data) write_array(o, f, mesh.n_elements(), "cell");
  o << "      </CellData>\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : mesh.nodes_m) o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  o << "        </DataArray>\n      </Points>\n      <Cells>\n"
    << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& q : mesh.quads) o << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  o << "        </DataArray>\n        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int e = 0; e < mesh.n_elements(); ++e) o << 4 * (e + 1) << ((e + 1) % 12 == 0 ? '\n' : ' ');
  o << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int e = 0; e < mesh.n_elements(); ++e) o << 9 << ((e + 1) % 24 == 0 ? '\n' : ' ');  // VTK_QUAD
  o << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  ::aero::io::write_file_atomic(path, o.str());
}

}  // namespace aero::structure::io
