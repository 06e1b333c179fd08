// structure_node's standalone command line, run as a separate process.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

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

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  const auto a = text.find(key);
  std::vector<double> v;
  if (a == std::string::npos) return v;
  const auto b = text.find('[', a), c = text.find(']', b);
  std::stringstream s(text.substr(b + 1, c - b - 1));
  std::string item;
  while (std::getline(s, item, ',')) v.push_back(std::stod(item));
  return v;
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
  const std::string j = slurp(d / "modes.json");
  const auto f = numbers_after(j, "\"frequencies_hz\"");
  ASSERT_EQ(f.size(), 6u) << j;
  for (int k = 1; k < 6; ++k) EXPECT_GT(f[k], f[k - 1]);
  EXPECT_GT(f[0], 0.0);
  EXPECT_NE(j.find("\"nodes\": 357"), std::string::npos) << j;      // 21 x 17 surface points
  EXPECT_NE(j.find("\"elements\": 320"), std::string::npos) << j;   // 20 x 16 quads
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
  const std::string j = slurp(d / "static.json");
  const std::regex step("\"tip_te_displacement_m\": \\[([^\\]]*)\\]");
  std::vector<double> uz;
  for (auto it = std::sregex_iterator(j.begin(), j.end(), step); it != std::sregex_iterator(); ++it) {
    std::stringstream s((*it)[1].str());
    std::string item;
    std::vector<double> u;
    while (std::getline(s, item, ',')) u.push_back(std::stod(item));
    ASSERT_EQ(u.size(), 3u);
    uz.push_back(u[2]);
  }
  ASSERT_EQ(uz.size(), 2u) << j;
  EXPECT_GT(uz[0], 0.0) << "a positive pressure jump must push the wing up (+z)";
  EXPECT_NEAR(uz[1], 3.0 * uz[0], 1e-9 * uz[1]) << "the linear model must be linear in the load";
  EXPECT_NE(j.find("\"pressure_pa\": 100"), std::string::npos) << j;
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
  const auto fg = numbers_after(slurp(d / "g.json"), "\"frequencies_hz\""), ff = numbers_after(slurp(d / "f.json"), "\"frequencies_hz\"");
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
    const std::string j = slurp(js);
    const std::regex step("\"tip_te_displacement_m\": \\[([^\\]]*)\\]");
    for (auto it = std::sregex_iterator(j.begin(), j.end(), step); it != std::sregex_iterator(); ++it) {
      std::stringstream s((*it)[1].str());
      std::string item;
      std::vector<double> u;
      while (std::getline(s, item, ',')) u.push_back(std::stod(item));
      uz[m].push_back(u.at(2));
    }
    ASSERT_EQ(uz[m].size(), 2u) << j;
  }
  std::printf("coarse wing tip u_z: 10 Pa linear %.6e, co-rotational %.6e; 1 psi %.5f vs %.5f\n", uz[0][0], uz[1][0],
              uz[0][1], uz[1][1]);
  EXPECT_NEAR(uz[1][0], uz[0][0], 0.005 * uz[0][0]);
  EXPECT_LT(uz[1][1], 0.95 * uz[0][1]);
  EXPECT_GT(uz[1][1], 0.0);
}
