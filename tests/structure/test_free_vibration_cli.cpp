// structure_node --free-vibration (structure_node/free_vibration.cpp), run as a process on the
// coarse delta wing with the linear model, started in the first mode (first_bending_mode).
// References:
//   - the modal frequency f1 of `structure_node --modal 1` (19.099 Hz, docs/structure.md table);
//   - average-acceleration Newmark on a linear undamped mode: exact energy conservation and the
//     discrete frequency omega_h dt = 2 atan(omega dt / 2), i.e. the period T_h = T (omega dt / 2)
//     / atan(omega dt / 2), +0.206 % at 40 steps a period (Hughes, "The Finite Element Method",
//     2000, Sec. 9.3: period elongation (omega dt)^2 / 12 to leading order).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/integration/process.hpp"
#include "common/io/json_file.hpp"

using aero::test::Process;
namespace fs = std::filesystem;

namespace {

const char* const kCase = AEROELASTIC_SOURCE_DIR "/configs/delta_wing_coarse.toml";

/// Member `key` of the JSON object in `path` (its first element when it is an array).
double json_number(const fs::path& path, const std::string& key) {
  const aero::io::Json j = aero::io::read_json_object(path.string());
  const aero::io::Json& v = j.at(key);
  return (v.is_array() ? v.at(0) : v).get<double>();
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    std::vector<double> c;
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name)
        for (const auto& r : rows) c.push_back(r[k]);
    return c;
  }
};

Csv read_csv(const fs::path& p) {
  std::ifstream in(p);
  Csv csv;
  std::string line, item;
  std::getline(in, line);
  std::stringstream h(line);
  while (std::getline(h, item, ',')) csv.header.push_back(item);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> r;
    while (std::getline(s, item, ',')) r.push_back(std::stod(item));
    csv.rows.push_back(r);
  }
  return csv;
}

}  // namespace

TEST(StructureNodeFreeVibration, LinearWingPeriodMatchesTheModalFrequency) {
  const fs::path dir = fs::temp_directory_path() / ("aero_sfv_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::string> common = {"--config", kCase, "--run-dir", dir.string(), "--model", "linear"};
  auto args = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  {
    Process modal(STRUCTURE_NODE_EXE, args({"--modal", "1", "--json", (dir / "modal.json").string()}),
                  (dir / "modal.log").string());
    ASSERT_EQ(modal.wait(30.0), 0) << modal.log();
  }
  const double f1 = json_number(dir / "modal.json", "frequencies_hz");
  EXPECT_NEAR(f1, 19.099, 0.001) << "docs/structure.md, matched coarse 21 x 17";
  const double T = 1.0 / f1, dt = T / 40.0;
  const int steps = 2 * 40 + 2;  // two periods: upward crossings of u_z at ~T and ~2T
  char dt_text[40];
  std::snprintf(dt_text, sizeof dt_text, "%.17g", dt);
  {
    Process fv(STRUCTURE_NODE_EXE,
               args({"--free-vibration", "--steps", std::to_string(steps), "--dt", dt_text, "--json",
                     (dir / "fv.json").string(), "--set", "structure.initial_condition=\"first_bending_mode\"",
                     "--set", "structure.initial_velocity_m_s=0.1"}),
               (dir / "fv.log").string());
    ASSERT_EQ(fv.wait(30.0), 0) << fv.log();
  }
  const Csv csv = read_csv(dir / "free_vibration.csv");
  ASSERT_EQ(csv.rows.size(), static_cast<std::size_t>(steps + 1));
  const std::vector<double> t = csv.column("time_s"), w = csv.column("tip_uz_m"), e = csv.column("total_j");
  ASSERT_EQ(w.size(), csv.rows.size());
  ASSERT_EQ(csv.column("tip_ux_m").size(), csv.rows.size());
  ASSERT_EQ(csv.column("kinetic_j").size(), csv.rows.size());
  // The period from the upward zero crossings of the trailing-edge tip's u_z (linear interpolation).
  std::vector<double> crossings;
  for (std::size_t k = 2; k < w.size(); ++k)
    if (w[k - 1] < 0.0 && w[k] >= 0.0) crossings.push_back(t[k] - (t[k] - t[k - 1]) * w[k] / (w[k] - w[k - 1]));
  ASSERT_EQ(crossings.size(), 2u);
  const double period = crossings[1] - crossings[0];
  const double half = std::acos(-1.0) / 40.0;  // omega dt / 2
  const double T_newmark = T * half / std::atan(half);
  double drift = 0.0;
  for (double x : e) drift = std::max(drift, std::abs(x / e[0] - 1.0));
  std::printf("free vibration, coarse wing, linear, 40 steps a period: period %.6f s, modal %.6f s (%+.3f %%), "
              "Newmark theory %.6f s (%+.4f %% off); energy drift %.2e\n",
              period, T, 100.0 * (period / T - 1.0), T_newmark, 100.0 * (period / T_newmark - 1.0), drift);
  EXPECT_NEAR(period, T, 0.005 * T);
  EXPECT_GT(w[10], 0.0) << "the mode starts moving the tip up";
  EXPECT_LT(drift, 1e-8) << "average acceleration conserves the energy of a linear undamped system";
  EXPECT_NEAR(json_number(dir / "fv.json", "period_s"), period, 1e-9 * T);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(StructureNodeFreeVibration, AMirroredReleaseGivesTheMirroredMotionOfTheVonKarmanWing) {
  // The flat wing is symmetric about its plane and the von Karman equations are invariant under
  // w -> -w with the in-plane displacements unchanged (the membrane strain carries w only through
  // w_,a w_,b: Timoshenko & Woinowsky-Krieger, "Theory of Plates and Shells", 1959, Sec. 96), so
  // the release with initial_velocity_m_s = -v must give u_z(t) = -u_z(+v, t) and the same u_x,
  // u_y. 2.5 m/s in the first mode gives about 20 mm of tip motion (2.5 / (2 pi 19.1 Hz)), where
  // the nonlinearity is visible: u_x, u_y of the tip are second order in w and nonzero.
  // Measured (Release): tip |u_z| <= 19.4 mm, |u_x|, |u_y| <= 0.95 mm; the mirrored runs differ by
  // 3.9e-13 m in u_z and 1.6e-14 m in plane (round-off: the two runs' sums are not in the same
  // order of signs). Asserted: 1e-9 of the amplitude (a real asymmetry would show at 1e-3).
  const fs::path dir = fs::temp_directory_path() / ("aero_sfv_mirror_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const double dt = 1.0 / (19.099 * 40.0);
  char dt_text[40];
  std::snprintf(dt_text, sizeof dt_text, "%.17g", dt);
  std::vector<Csv> runs;
  for (const char* v : {"2.5", "-2.5"}) {
    const fs::path d = dir / (v[0] == '-' ? "down" : "up");
    fs::create_directories(d);
    Process fv(STRUCTURE_NODE_EXE,
               {"--config", kCase, "--run-dir", d.string(), "--model", "von-karman", "--free-vibration", "--steps", "60",
                "--dt", dt_text, "--set", "structure.initial_condition=\"first_bending_mode\"", "--set",
                std::string("structure.initial_velocity_m_s=") + v},
               (d / "fv.log").string());
    ASSERT_EQ(fv.wait(60.0), 0) << fv.log();
    runs.push_back(read_csv(d / "free_vibration.csv"));
  }
  ASSERT_EQ(runs[0].rows.size(), 61u);
  ASSERT_EQ(runs[1].rows.size(), 61u);
  const std::vector<double> wu = runs[0].column("tip_uz_m"), wd = runs[1].column("tip_uz_m");
  const std::vector<double> xu = runs[0].column("tip_ux_m"), xd = runs[1].column("tip_ux_m");
  const std::vector<double> yu = runs[0].column("tip_uy_m"), yd = runs[1].column("tip_uy_m");
  double w_max = 0.0, inplane_max = 0.0, err_w = 0.0, err_inplane = 0.0;
  for (std::size_t k = 0; k < wu.size(); ++k) {
    w_max = std::max(w_max, std::abs(wu[k]));
    inplane_max = std::max({inplane_max, std::abs(xu[k]), std::abs(yu[k])});
    err_w = std::max(err_w, std::abs(wu[k] + wd[k]));
    err_inplane = std::max({err_inplane, std::abs(xu[k] - xd[k]), std::abs(yu[k] - yd[k])});
  }
  std::printf("von Karman wing released up and down: tip |u_z| <= %.3e m, |u_x|, |u_y| <= %.3e m; "
              "|u_z,up + u_z,down| <= %.2e m, in-plane difference <= %.2e m\n",
              w_max, inplane_max, err_w, err_inplane);
  EXPECT_GT(w_max, 0.015) << "the release should reach about 20 mm";
  EXPECT_GT(inplane_max, 1e-5) << "no in-plane motion: the nonlinear coupling is not exercised";
  EXPECT_LE(err_w, 1e-9 * w_max) << "the downward release is not the mirror image of the upward one";
  EXPECT_LE(err_inplane, 1e-9 * w_max) << "the in-plane motion differs between the mirrored releases";
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}
