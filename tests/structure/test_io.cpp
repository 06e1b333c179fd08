// Structure I/O: Gmsh .msh reading and writing, the Gmsh wing mesher, VTK output.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "structure_node/io/gmsh_wing_mesher.hpp"
#include "structure_node/io/msh_reader.hpp"
#include "structure_node/io/vtu_writer.hpp"

using namespace aero::structure;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("structure_io_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}
std::string error_of_msh(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)io::read_msh(in, "test.msh");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MshFile, WriteReadRoundTripKeepsNodesAndQuads) {
  aero::geometry::CroppedDeltaPlanform pf;
  const ShellMesh m = matched_wing_mesh(pf, {7, 5, 0.5, 0.5});
  const fs::path p = scratch("wing.msh");
  io::write_msh(p.string(), m);
  const ShellMesh r = io::read_msh(p.string());
  ASSERT_EQ(r.n_nodes(), m.n_nodes());
  ASSERT_EQ(r.n_elements(), m.n_elements());
  for (int v = 0; v < m.n_nodes(); ++v) EXPECT_EQ((r.nodes_m[v] - m.nodes_m[v]).norm(), 0.0);
  for (int e = 0; e < m.n_elements(); ++e) EXPECT_EQ(r.quads[e], m.quads[e]);
}

TEST(MshFile, ReadsAGmshStyleFileWithEntitiesAndLineElements) {
  // Two unit quads, clockwise as written (the reader turns them counter-clockwise), unused point
  // node 9, line elements on the boundary ignored.
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n1 0 0 1\n1 0 0 0 0\n1 0 0 0 2 1 0 0 0\n$EndEntities\n"
      "$Nodes\n2 7 1 9\n0 1 0 1\n9\n5 5 0\n2 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n$EndNodes\n"
      "$Elements\n2 3 1 3\n1 1 1 1\n1 1 2\n2 1 3 2\n2 1 4 5 2\n3 2 5 6 3\n$EndElements\n";
  std::istringstream in(text);
  const ShellMesh m = io::read_msh(in, "two_quads.msh");
  EXPECT_EQ(m.n_nodes(), 6);
  ASSERT_EQ(m.n_elements(), 2);
  for (int e = 0; e < 2; ++e) {
    const auto X = m.element_nodes(e);
    const double cross_z = (X(2, 0) - X(0, 0)) * (X(3, 1) - X(1, 1)) - (X(2, 1) - X(0, 1)) * (X(3, 0) - X(1, 0));
    EXPECT_GT(cross_z, 0.0) << "element " << e << " must be counter-clockwise from +z";
  }
}

TEST(MshFile, RejectsTrianglesOldVersionsAndMissingFilesClearly) {
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n";
  EXPECT_NE(error_of_msh(head + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n").find("recombine"), std::string::npos);
  EXPECT_NE(error_of_msh("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n").find("MSH 4.1"), std::string::npos);
  EXPECT_NE(error_of_msh(head).find("no $Nodes or no $Elements"), std::string::npos);
  // Counts are not trusted with memory; they are checked against what the file holds.
  const std::string fmt = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  EXPECT_NE(error_of_msh(fmt + "$Nodes\n1 999999999999999999 1 3\n2 1 0 999999999999999999\n1\n").find("unexpected end of file"),
            std::string::npos);
  EXPECT_NE(error_of_msh(fmt + "$Nodes\n1 4 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n").find("says 4 nodes, the blocks hold 3"),
            std::string::npos);
  EXPECT_NE(error_of_msh(fmt + "$Nodes\n1 3 1 3\n2 1 0 3\n1\n1\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n").find("node tag 1 is defined twice"),
            std::string::npos);
  EXPECT_NE(error_of_msh(fmt + "$Nodes\nx\n").find("expected 'numEntityBlocks numNodes"), std::string::npos);
  EXPECT_NE(error_of_msh(fmt + "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 nan 0\n$EndNodes\n").find("expected node coordinates"),
            std::string::npos);
  EXPECT_NE(error_of_msh(head + "$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 9\n$EndElements\n").find("undefined node tag 9"),
            std::string::npos);
  try {
    io::read_msh("/nonexistent/wing.msh");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/wing.msh"), std::string::npos);
  }
}

TEST(GmshWingMesher, QuadMeshOfRequestedSizeClampedAtTheRoot) {
  aero::geometry::CroppedDeltaPlanform pf;
  io::GmshMeshReport rep;
  const ShellMesh m = io::gmsh_wing_mesh(pf, 262, &rep);
  EXPECT_EQ(rep.elements, m.n_elements());
  EXPECT_NEAR(m.n_elements(), 262, 0.05 * 262) << "element count far from the request";
  EXPECT_FALSE(m.clamped_nodes.empty());
  for (int v : m.clamped_nodes) EXPECT_NEAR(m.nodes_m[v].y(), 0.0, 1e-12);
  // The quads tile the planform: their area is the trapezoid's, (c_r + c_t) b / 2.
  double area = 0.0;
  for (int e = 0; e < m.n_elements(); ++e) {
    const auto X = m.element_nodes(e);
    const double a = 0.5 * ((X(2, 0) - X(0, 0)) * (X(3, 1) - X(1, 1)) - (X(2, 1) - X(0, 1)) * (X(3, 0) - X(1, 0)));
    EXPECT_GT(a, 0.0) << "element " << e;
    area += a;
  }
  const double exact = 0.5 * (pf.root_chord_m + pf.tip_chord_m()) * pf.semispan_m;
  EXPECT_NEAR(area, exact, 1e-10 * exact);
}

TEST(VtuOutput, WritesPointsCellsAndFieldsAndRejectsWrongSizes) {
  const ShellMesh m = rectangle_mesh(1.0, 1.0, 2, 1);
  const fs::path p = scratch("plate.vtu");
  Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(6 * m.n_nodes(), 0.0, 1.0);
  io::write_vtu(p.string(), m, io::displacement_fields("mode_1_", u), {{"id", 1, {0.0, 1.0}}});
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  EXPECT_NE(t.find("NumberOfPoints=\"6\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"mode_1_displacement\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"mode_1_rotation\""), std::string::npos);
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  EXPECT_THROW(io::write_vtu(p.string(), m, {{"bad", 3, {1.0}}}), std::runtime_error);
}
