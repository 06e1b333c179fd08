// PLOT3D round trips and the reader's errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/io/plot3d.hpp"

namespace aero::fluid {
namespace {

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fluid_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(Plot3d, RoundTripBothForms) {
  const auto g = make_periodic_box({5, 4, 3}, {1.0, 2.0, 3.0}, 0.05);
  io::Plot3dGrid p{g.n, g.xyz};
  for (auto form : {io::Plot3dForm::formatted, io::Plot3dForm::unformatted}) {
    const auto path = tmp_path(form == io::Plot3dForm::formatted ? "a.xyz" : "b.xyz");
    io::write_plot3d(path, p, form);
    const auto r = io::read_plot3d(path);
    EXPECT_EQ(r.n, g.n);
    ASSERT_EQ(r.xyz.size(), g.xyz.size());
    for (std::size_t q = 0; q < g.xyz.size(); ++q) EXPECT_DOUBLE_EQ(r.xyz[q], g.xyz[q]);
    std::filesystem::remove(path);
  }
}

TEST(Plot3d, TruncatedFileNamesTheProblem) {
  const auto path = tmp_path("bad.xyz");
  {
    std::ofstream o(path);
    o << "3 3 3\n1 2 3\n";
  }
  try {
    io::read_plot3d(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(io::read_plot3d(tmp_path("missing.xyz")), std::runtime_error);
}

}  // namespace
}  // namespace aero::fluid
