// Geometry checks of a grid read from a file (grid_check.hpp): the case's own grid passes; a grid
// of another wing (scaled, moved) or with two planes swapped is refused, naming the node.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

#include "tests/fluid/delta_case.hpp"
#include "fluid_node/core/grid_check.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/io/plot3d.hpp"

namespace aero::fluid {
namespace {

std::string error_of(const StructuredGrid& ref, const std::vector<double>& xyz, const geometry::CroppedDeltaPlanform& pf) {
  try {
    check_grid_geometry(ref, xyz, pf);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void swap_planes(const StructuredGrid& g, std::vector<double>& xyz, int dir, int a, int b) {
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        std::array<int, 3> p{i, j, k};
        if (p[static_cast<std::size_t>(dir)] != a) continue;
        std::array<int, 3> q = p;
        q[static_cast<std::size_t>(dir)] = b;
        for (int c = 0; c < 3; ++c) std::swap(xyz[3 * g.index(p[0], p[1], p[2]) + c], xyz[3 * g.index(q[0], q[1], q[2]) + c]);
      }
}

class GridCheck : public ::testing::Test {
 protected:
  DeltaWingGridSpec spec = testing::coarse_delta_spec();
  StructuredGrid g = make_delta_wing_grid(spec);
};

TEST_F(GridCheck, TheCasesOwnGridPasses) {
  EXPECT_EQ(error_of(g, g.xyz, spec.planform), "");
  // Rounded to single precision (a grid written in float) it still passes.
  std::vector<double> f(g.xyz.begin(), g.xyz.end());
  for (double& v : f) v = static_cast<float>(v);
  EXPECT_EQ(error_of(g, f, spec.planform), "");
}

TEST_F(GridCheck, AGridScaledByTwoIsRefused) {
  std::vector<double> x = g.xyz;
  for (double& v : x) v *= 2.0;
  EXPECT_NE(error_of(g, x, spec.planform).find("the grid is of another wing (scaled or moved)"), std::string::npos);
}

TEST_F(GridCheck, AMovedGridIsRefused) {
  std::vector<double> x = g.xyz;
  for (std::size_t p = 0; p < g.points(); ++p) x[3 * p + 2] += 0.01;  // 10 tolerances up
  EXPECT_NE(error_of(g, x, spec.planform).find("root chords from the planform's corner"), std::string::npos);
}

TEST_F(GridCheck, SwappedPlanesAreRefusedInEveryDirection) {
  for (int dir = 0; dir < 3; ++dir) {
    std::vector<double> x = g.xyz;
    swap_planes(g, x, dir, 3, 4);
    const std::string msg = error_of(g, x, spec.planform);
    EXPECT_NE(msg.find("is inside out or flat"), std::string::npos) << dir << ": " << msg;
  }
  // The two planes of the wing slot swapped: the upper surface below the lower one.
  std::vector<double> x = g.xyz;
  swap_planes(g, x, 2, g.slot->k_lower, g.slot->k_lower + 1);
  EXPECT_NE(error_of(g, x, spec.planform).find("inside out"), std::string::npos);
}

TEST_F(GridCheck, AWingNodeOffThePlanformIsRefused) {
  std::vector<double> x = g.xyz;
  const auto& s = *g.slot;
  const int i = (s.i0 + s.i1) / 2;
  // A tip node 5 tolerances beyond the tip, on both slot planes (so no cell turns inside out).
  for (int k = s.k_lower; k <= s.k_lower + 1; ++k) x[3 * g.index(i, s.j1, k) + 1] += 0.005;
  const std::string msg = error_of(g, x, spec.planform);
  EXPECT_NE(msg.find("is off the [case] planform"), std::string::npos) << msg;
  x = g.xyz;
  x[3 * g.index(0, 0, 0)] = std::nan("");
  EXPECT_NE(error_of(g, x, spec.planform).find("(0, 0, 0) has a coordinate that is not a finite number"), std::string::npos);
}

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("grid_check_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string read_error(const std::string& path) {
  try {
    (void)io::read_plot3d(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Plot3dReader, SizesAreCheckedAgainstTheFileBeforeMemoryIsTaken) {
  const std::string path = tmp_path("huge.xyz");
  std::ofstream(path) << "100000 100000 100000\n0 0 0\n";
  EXPECT_NE(read_error(path).find("more than the 20000000 this solver takes"), std::string::npos) << read_error(path);
  std::ofstream(path) << "1000 1000 10\n0 0 0\n";
  EXPECT_NE(read_error(path).find("bytes cannot hold the 30000000 coordinates"), std::string::npos) << read_error(path);
  {
    std::ofstream o(path);
    o << "2 2 2\n";
    for (int q = 0; q < 23; ++q) o << "1 ";
    o << "nan\n";  // operator>> reads no nan: the 24th coordinate is unreadable
  }
  EXPECT_NE(read_error(path).find("unreadable"), std::string::npos) << read_error(path);
  std::filesystem::remove(path);
}

TEST(Plot3dReader, ABinaryFileWithAWrongRecordIsRefused) {
  const auto g = make_periodic_box({3, 3, 3}, {1.0, 1.0, 1.0}, 0.0);
  const std::string path = tmp_path("b.xyz");
  io::write_plot3d(path, {g.n, g.xyz}, io::Plot3dForm::unformatted);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 9);  // cut in the coordinates
  EXPECT_NE(read_error(path).find("truncated, or more than one block"), std::string::npos) << read_error(path);
  std::string bad = bytes;
  bad[bad.size() - 4] = 7;  // the closing record marker
  std::ofstream(path, std::ios::binary) << bad;
  EXPECT_NE(read_error(path).find("closing marker"), std::string::npos) << read_error(path);
  bad = bytes;
  const double inf = std::numeric_limits<double>::infinity();
  bad.replace(24, 8, reinterpret_cast<const char*>(&inf), 8);
  std::ofstream(path, std::ios::binary) << bad;
  EXPECT_NE(read_error(path).find("is not a finite number"), std::string::npos) << read_error(path);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace aero::fluid
