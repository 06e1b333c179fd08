#include "structure_node/io/msh_reader.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/Geometry>

#include "common/error/failure.hpp"
#include "common/io/atomic_file.hpp"

namespace aero::structure::io {

namespace {

class Lines {
 public:
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++n_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string must(const char* what) {
    std::string l;
    if (!next(l)) fail(std::string("unexpected end of file while reading ") + what);
    return l;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Failure(ExitCode::input, name_ + ":" + std::to_string(n_) + ": " + what);
  }

 private:
  std::istream& in_;
  std::string name_;
  int n_ = 0;
};

}  // namespace

void orient_quads_up(ShellMesh& mesh) {
  for (auto& q : mesh.quads) {
    const Eigen::Vector3d d13 = mesh.nodes_m[q[2]] - mesh.nodes_m[q[0]];
    const Eigen::Vector3d d24 = mesh.nodes_m[q[3]] - mesh.nodes_m[q[1]];
    if (d13.cross(d24).z() < 0.0) std::swap(q[1], q[3]);
  }
}

ShellMesh read_msh(std::istream& in, const std::string& name) {
  Lines L(in, name);
  ShellMesh mesh;
  std::unordered_map<std::size_t, int> index;  // node tag -> index
  std::vector<std::array<std::size_t, 4>> quad_tags;
  bool have_format = false, have_nodes = false, have_elements = false;
  std::string line;
  while (L.next(line)) {
    if (line == "$MeshFormat") {
      std::istringstream s(L.must("$MeshFormat"));
      double version = 0;
      int file_type = -1;
      if (!(s >> version >> file_type)) L.fail("expected 'version file-type data-size' after $MeshFormat (e.g. 4.1 0 8)");
      if (version < 4.1 - 1e-9 || version >= 5.0)
        L.fail("MSH version " + std::to_string(version) + " is not supported: save the mesh as MSH 4.1 (gmsh -format msh41)");
      if (file_type != 0) L.fail("binary MSH is not supported: save the mesh as ASCII (Mesh.Binary = 0)");
      have_format = true;
    } else if (line == "$Nodes") {
      if (!have_format) L.fail("$Nodes before $MeshFormat");
      if (have_nodes) L.fail("a second $Nodes section (one is expected)");
      std::size_t blocks = 0, total = 0, lo = 0, hi = 0;
      if (!(std::istringstream(L.must("$Nodes header")) >> blocks >> total >> lo >> hi))
        L.fail("expected 'numEntityBlocks numNodes minNodeTag maxNodeTag' after $Nodes");
      // No memory is taken on the word of a count: the vectors grow with the lines actually read,
      // so a count of 10^18 ends at the end of the file, not in an allocation.
      for (std::size_t b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, parametric = 0;
        std::size_t n = 0;
        if (!(std::istringstream(L.must("node block header")) >> dim >> tag >> parametric >> n))
          L.fail("expected a node block header 'entityDim entityTag parametric numNodesInBlock'");
        if (parametric != 0) L.fail("parametric node coordinates are not supported: save without them (Mesh.SaveParametric = 0)");
        std::vector<std::size_t> tags;
        for (std::size_t k = 0; k < n; ++k) {
          std::istringstream s(L.must("node tag"));
          std::size_t t = 0;
          if (!(s >> t)) L.fail("expected a node tag");
          tags.push_back(t);
        }
        for (std::size_t k = 0; k < n; ++k) {
          std::istringstream s(L.must("node coordinates"));
          double x, y, z;
          if (!(s >> x >> y >> z)) L.fail("expected node coordinates x y z (finite numbers)");
          if (!index.emplace(tags[k], mesh.n_nodes()).second) L.fail("node tag " + std::to_string(tags[k]) + " is defined twice");
          mesh.nodes_m.emplace_back(x, y, z);
        }
      }
      if (static_cast<std::size_t>(mesh.n_nodes()) != total)
        L.fail("the $Nodes header says " + std::to_string(total) + " nodes, the blocks hold " + std::to_string(mesh.n_nodes()));
      if (L.must("$EndNodes") != "$EndNodes") L.fail("expected $EndNodes");
      have_nodes = true;
    } else if (line == "$Elements") {
      if (!have_format) L.fail("$Elements before $MeshFormat");
      if (have_elements) L.fail("a second $Elements section (one is expected)");
      std::size_t blocks = 0, total = 0, lo = 0, hi = 0;
      if (!(std::istringstream(L.must("$Elements header")) >> blocks >> total >> lo >> hi))
        L.fail("expected 'numEntityBlocks numElements minElementTag maxElementTag' after $Elements");
      for (std::size_t b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, type = 0;
        std::size_t n = 0;
        if (!(std::istringstream(L.must("element block header")) >> dim >> tag >> type >> n))
          L.fail("expected an element block header 'entityDim entityTag elementType numElementsInBlock'");
        if (type != 3 && type != 1 && type != 15) {
          L.fail("element type " + std::to_string(type) + (type == 2 ? " (triangles)" : "") +
                 " is not supported: the structure needs four-node quads (type 3); recombine the mesh "
                 "(Mesh.RecombineAll = 1)");
        }
        for (std::size_t k = 0; k < n; ++k) {
          std::istringstream s(L.must("element"));
          std::size_t etag = 0;
          if (!(s >> etag)) L.fail("expected an element tag");
          if (type != 3) continue;
          std::array<std::size_t, 4> q;
          if (!(s >> q[0] >> q[1] >> q[2] >> q[3])) L.fail("expected four node tags of a quad");
          quad_tags.push_back(q);
        }
      }
      if (L.must("$EndElements") != "$EndElements") L.fail("expected $EndElements");
      have_elements = true;
    }
  }
  if (!have_nodes || !have_elements) L.fail("no $Nodes or no $Elements section: is this a Gmsh .msh file?");
  if (quad_tags.empty()) L.fail("the mesh has no quadrilaterals");
  for (const auto& q : quad_tags) {
    std::array<int, 4> e;
    for (int a = 0; a < 4; ++a) {
      auto it = index.find(q[a]);
      if (it == index.end()) L.fail("a quad refers to the undefined node tag " + std::to_string(q[a]));
      e[a] = it->second;
    }
    mesh.quads.push_back(e);
  }
  // Drop nodes that no quad uses (e.g. geometry points), keeping the order.
  std::vector<int> used(mesh.n_nodes(), -1);
  int n_used = 0;
  for (const auto& q : mesh.quads)
    for (int v : q) used[v] = 0;
  std::vector<Eigen::Vector3d> kept;
  for (int v = 0; v < mesh.n_nodes(); ++v)
    if (used[v] == 0) {
      used[v] = n_used++;
      kept.push_back(mesh.nodes_m[v]);
    }
  for (auto& q : mesh.quads)
    for (int& v : q) v = used[v];
  mesh.nodes_m = std::move(kept);
  orient_quads_up(mesh);
  try {
    mesh.validate();
  } catch (const std::invalid_argument& e) {
    throw Failure(ExitCode::input, name + ": " + e.what());
  }
  return mesh;
}

ShellMesh read_msh(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Failure(ExitCode::input, "cannot open mesh file " + path + ": check [structure] mesh_file");
  return read_msh(in, path);
}

void write_msh(const std::string& path, const ShellMesh& mesh) {
  std::ostringstream o;
  o.precision(17);
  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  o << "$Nodes\n1 " << mesh.n_nodes() << " 1 " << mesh.n_nodes() << "\n2 1 0 " << mesh.n_nodes() << "\n";
  for (int v = 0; v < mesh.n_nodes(); ++v) o << v + 1 << "\n";
  for (const auto& p : mesh.nodes_m) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  o << "$EndNodes\n$Elements\n1 " << mesh.n_elements() << " 1 " << mesh.n_elements() << "\n2 1 3 " << mesh.n_elements()
    << "\n";
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const auto& q = mesh.quads[e];
    o << e + 1 << " " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  }
  o << "$EndElements\n";
  ::aero::io::write_file_atomic(path, o.str());
}

}  // namespace aero::structure::io
