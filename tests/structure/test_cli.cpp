// structure_node's standalone command line, run as a separate process.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "common/io/json_file.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kExe = STRUCTURE_NODE_EXE;
const std::string kConfigs = std::string(AEROELASTIC_SOURCE_DIR) + "/configs";

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("structure_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Runs the command, returns the exit status; stderr+stdout to `log`.
int run(const std::string& args, std::string* log = nullptr) {
  const fs::path out = scratch() / "out.log";
  const int rc = std::system((kExe + " " + args + " > " + out.string() + " 2>&1").c_str());
  if (log) {
    std::ifstream in(out);
    std::stringstream s;
    s << in.rdbuf();
    *log = s.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

using aero::io::Json;
Json read_json(const fs::path& p) { return aero::io::read_json_object(p.string()); }

/// tip_te_displacement_m[2] of every load step of a --static-pressure result.
std::vector<double> tip_uz(const Json& j) {
  std::vector<double> uz;
  for (const Json& step : j.at("load_steps")) uz.push_back(step.at("tip_te_displacement_m").at(2).get<double>());
  return uz;
}
}  // namespace

TEST(StructureNodeCli, ModalWritesJsonAndModeShapes) {
  const fs::path d = scratch();
  std::string log;
  ASSERT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --modal 6 --json " + (d / "modes.json").string() +
                    " --run-dir " + (d / "run").string(),
                &log),
            0)
      << log;
  const Json j = read_json(d / "modes.json");
  const auto f = j.at("frequencies_hz").get<std::vector<double>>();
  ASSERT_EQ(f.size(), 6u) << j;
  for (int k = 1; k < 6; ++k) EXPECT_GT(f[k], f[k - 1]);
  EXPECT_GT(f[0], 0.0);
  EXPECT_EQ(j.at("nodes"), 357) << j;     // 21 x 17 surface points
  EXPECT_EQ(j.at("elements"), 320) << j;  // 20 x 16 quads
  EXPECT_TRUE(fs::exists(d / "run" / "structure_modes.vtu"));
  EXPECT_TRUE(fs::exists(d / "run" / "structure_mesh.vtu"));
  EXPECT_NE(log.find("aspect ratio"), std::string::npos) << "element quality report missing from the log";
}

TEST(StructureNodeCli, LinearStaticPressureIsLinearAndPushesUp) {
  const fs::path d = scratch();
  std::string log;
  ASSERT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --model linear --static-pressure 100,300 --json " +
                    (d / "static.json").string() + " --run-dir " + (d / "run").string(),
                &log),
            0)
      << log;
  const Json j = read_json(d / "static.json");
  for (const Json& step : j.at("load_steps")) EXPECT_EQ(step.at("tip_te_displacement_m").size(), 3u) << j;
  const std::vector<double> uz = tip_uz(j);
  ASSERT_EQ(uz.size(), 2u) << j;
  EXPECT_GT(uz[0], 0.0) << "a positive pressure jump must push the wing up (+z)";
  EXPECT_NEAR(uz[1], 3.0 * uz[0], 1e-9 * uz[1]) << "the linear model must be linear in the load";
  EXPECT_EQ(j.at("load_steps").at(0).at("pressure_pa"), 100.0) << j;
}

TEST(StructureNodeCli, BadInputFailsWithAClearMessage) {
  std::string log;
  EXPECT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --set structure.thickness_m=-1 --modal 2", &log), 2);
  EXPECT_NE(log.find("thickness_m"), std::string::npos) << log;
  EXPECT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --modal 0", &log), 2);
  EXPECT_NE(log.find("--modal"), std::string::npos) << log;
  EXPECT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --set structure.mesh=file --modal 2", &log), 2);
  EXPECT_NE(log.find("mesh_file"), std::string::npos) << log;
  const fs::path d = scratch();
  EXPECT_NE(run("--config " + kConfigs + "/delta_wing_coarse.toml --set structure.mesh=file --set structure.mesh_file=\\\"" +
                    (d / "missing.msh").string() + "\\\" --modal 2 --json " + (d / "x.json").string(),
                &log),
            0);
  EXPECT_NE(log.find("missing.msh"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "x.json")) << "nothing may be written on failure";
}

TEST(StructureNodeCli, GmshMeshSavedAndReadBackGivesTheSameModes) {
  // mesh = "gmsh" saves RUN_DIR/structure_mesh.msh; mesh = "file" on that file must give the
  // same frequencies (the .msh writer and reader lose nothing that matters).
  const fs::path d = scratch();
  std::string log;
  const std::string base = "--config " + kConfigs + "/delta_wing_coarse.toml --modal 4 --run-dir " + (d / "g").string();
  ASSERT_EQ(run(base + " --set structure.mesh=gmsh --set structure.mesh_target_elements=262 --json " +
                    (d / "g.json").string(),
                &log),
            0)
      << log;
  ASSERT_TRUE(fs::exists(d / "g" / "structure_mesh.msh"));
  ASSERT_EQ(run(base + " --set structure.mesh=file --set structure.mesh_file=\\\"" + (d / "g" / "structure_mesh.msh").string() +
                    "\\\" --json " + (d / "f.json").string(),
                &log),
            0)
      << log;
  const auto fg = read_json(d / "g.json").at("frequencies_hz").get<std::vector<double>>();
  const auto ff = read_json(d / "f.json").at("frequencies_hz").get<std::vector<double>>();
  ASSERT_EQ(fg.size(), 4u);
  ASSERT_EQ(ff.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(ff[k], fg[k], 1e-8 * fg[k]) << "mode " << k + 1;
}

TEST(StructureNodeCli, CorotationalStaticPressureAgreesAtSmallLoadAndStiffensAtLarge) {
  // Coarse wing: at 10 Pa (tip deflection ~0.2 mm = 0.2 t) the co-rotational model matches the
  // linear one within 0.5%; at 1 psi (w ~ 120 t) membrane action makes it stiffer than linear.
  const fs::path d = scratch();
  std::vector<double> uz[2];
  const char* models[2] = {"linear", "corotational"};
  for (int m = 0; m < 2; ++m) {
    std::string log;
    const fs::path js = d / (std::string(models[m]) + ".json");
    ASSERT_EQ(run("--config " + kConfigs + "/delta_wing_coarse.toml --model " + models[m] +
                      " --static-pressure 10,6894.757 --json " + js.string() + " --run-dir " + (d / "run").string(),
                  &log),
              0)
        << log;
    const Json j = read_json(js);
    uz[m] = tip_uz(j);
    ASSERT_EQ(uz[m].size(), 2u) << j;
  }
  std::printf("coarse wing tip u_z: 10 Pa linear %.6e, co-rotational %.6e; 1 psi %.5f vs %.5f\n", uz[0][0], uz[1][0],
              uz[0][1], uz[1][1]);
  EXPECT_NEAR(uz[1][0], uz[0][0], 0.005 * uz[0][0]);
  EXPECT_LT(uz[1][1], 0.95 * uz[0][1]);
  EXPECT_GT(uz[1][1], 0.0);
}
