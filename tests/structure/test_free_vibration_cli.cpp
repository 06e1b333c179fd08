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
