#include "structure_node/io/gmsh_wing_mesher.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <gmsh.h>

#include "structure_node/io/msh_reader.hpp"

namespace aero::structure::io {

namespace {

// gmsh::initialize / finalize around one use (Gmsh holds global state).
struct GmshSession {
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
  }
  ~GmshSession() { gmsh::finalize(); }
};

// One Gmsh run at size h [m]; `triangles` receives how many triangles recombination left (the
// mesh is then not usable).
ShellMesh mesh_once(const geometry::CroppedDeltaPlanform& pf, double h, std::size_t& triangles) {
  gmsh::clear();
  gmsh::model::add("cropped_delta_wing");
  const double b = pf.semispan_m;
  const int p1 = gmsh::model::geo::addPoint(0.0, 0.0, 0.0, h);           // root LE
  const int p2 = gmsh::model::geo::addPoint(pf.x_te(0.0), 0.0, 0.0, h);  // root TE
  const int p3 = gmsh::model::geo::addPoint(pf.x_te(b), b, 0.0, h);      // tip TE
  const int p4 = gmsh::model::geo::addPoint(pf.x_le(b), b, 0.0, h);      // tip LE
  const int l1 = gmsh::model::geo::addLine(p1, p2), l2 = gmsh::model::geo::addLine(p2, p3);
  const int l3 = gmsh::model::geo::addLine(p3, p4), l4 = gmsh::model::geo::addLine(p4, p1);
  const int loop = gmsh::model::geo::addCurveLoop({l1, l2, l3, l4});
  const int surf = gmsh::model::geo::addPlaneSurface({loop});
  gmsh::model::geo::synchronize();
  gmsh::option::setNumber("Mesh.Algorithm", 6);               // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);  // Blossom
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::model::mesh::setRecombine(2, surf);
  gmsh::model::mesh::generate(2);

  std::vector<std::size_t> tags;
  std::vector<double> xyz, par;
  gmsh::model::mesh::getNodes(tags, xyz, par, -1, -1, false, false);
  ShellMesh m;
  std::unordered_map<std::size_t, int> index;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    index[tags[k]] = static_cast<int>(k);
    m.nodes_m.emplace_back(xyz[3 * k], xyz[3 * k + 1], 0.0);
  }
  std::vector<std::size_t> etags, enodes;
  gmsh::model::mesh::getElementsByType(2, etags, enodes, surf);
  triangles = etags.size();
  etags.clear();
  enodes.clear();
  gmsh::model::mesh::getElementsByType(3, etags, enodes, surf);
  for (std::size_t e = 0; e < etags.size(); ++e) {
    std::array<int, 4> q;
    for (int a = 0; a < 4; ++a) q[a] = index.at(enodes[4 * e + a]);
    m.quads.push_back(q);
  }
  orient_quads_up(m);
  return m;
}

}  // namespace

ShellMesh gmsh_wing_mesh(const geometry::CroppedDeltaPlanform& planform, int target_elements, GmshMeshReport* report) {
  planform.validate();
  if (target_elements < 4) throw std::invalid_argument("gmsh_wing_mesh: at least 4 elements are needed");
  const double b = planform.semispan_m;
  const double area = 0.5 * (planform.chord(0.0) + planform.chord(b)) * b;
  GmshSession session;
  double h = std::sqrt(area / target_elements);
  ShellMesh best;
  double best_h = h;
  int attempts = 0;
  std::size_t triangles = 0;
  for (; attempts < 12; ++attempts) {
    ShellMesh m;
    try {
      m = mesh_once(planform, h, triangles);
    } catch (const std::string& e) {  // the Gmsh API throws its last error as a string
      throw std::runtime_error("Gmsh failed at size " + std::to_string(h) + " m: " + e);
    }
    const int n = m.n_elements() + static_cast<int>(triangles);
    if (triangles == 0 &&
        (best.quads.empty() || std::abs(n - target_elements) < std::abs(best.n_elements() - target_elements))) {
      best = std::move(m);
      best_h = h;
    }
    if (!best.quads.empty() && std::abs(best.n_elements() - target_elements) <= std::max(1, target_elements / 100)) break;
    // n ~ area / h^2; a mesh with leftover triangles is retried at a slightly different size.
    h *= std::sqrt(static_cast<double>(n) / target_elements) * (triangles ? 1.003 : 1.0);
  }
  if (best.quads.empty())
    throw std::runtime_error("Gmsh left triangles after recombination at every size tried for " +
                             std::to_string(target_elements) + " elements; try another mesh_target_elements");
  best.clamped_nodes = nodes_on_root(best, 1e-9 * planform.root_chord_m);
  if (report) *report = {target_elements, best.n_elements(), best_h, attempts + 1};
  return best;
}

}  // namespace aero::structure::io
