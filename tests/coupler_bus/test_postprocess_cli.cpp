// The postprocess executable and scripts/postprocess.sh as processes: a synthetic run folder
// (history.csv of y = A cos(2 pi f t) with a known A and f, and a summary.json of the coupler)
// is analysed; the figures are merged into summary.json with the coupler's members kept; a
// missing or malformed history.csv is a clear error with exit status 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "common/io/json_file.hpp"

using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / ("aero_postprocess_" + std::to_string(::getpid()) + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `command`, returns (exit status, stdout + stderr).
std::pair<int, std::string> run(const std::string& command) {
  std::string out;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = ::pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

void write_cosine_history(const fs::path& dir, double amp, double f, double dt, int n) {
  std::ofstream o(dir / "history.csv");
  o << "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,fluid_residual,"
       "newton_iterations\n";
  char line[256];
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    std::snprintf(line, sizeof line, "%d,%.17g,0,0,%.17g,3,1,1e-10,1e-6,1e-5,6\n", k, t,
                  amp * std::cos(2.0 * std::acos(-1.0) * f * t));
    o << line;
  }
}

}  // namespace

TEST(PostprocessCli, MergesTheFiguresIntoSummaryJson) {
  const fs::path d = fresh_dir();
  write_cosine_history(d, 4e-3, 25.0, 5e-4, 4000);  // 80 samples a cycle, 50 cycles
  std::ofstream(d / "summary.json") << "{\"case\": \"synthetic\", \"steps_done\": 4000}\n";
  const auto [rc, out] = run(std::string(AERO_POSTPROCESS) + " " + d.string());
  ASSERT_EQ(rc, 0) << out;
  // The verdict leads, on the terminal and in summary.json.
  EXPECT_EQ(out.substr(0, out.find('\n')), "limit cycle: 4.000 +- 0.000 mm at 25.00 Hz (settled)") << out;
  const Json j = read_json_object((d / "summary.json").string());
  EXPECT_EQ(j.begin().key(), "verdict");
  EXPECT_EQ(json_string(j, "verdict"), "limit cycle: 4.000 +- 0.000 mm at 25.00 Hz (settled)");
  EXPECT_EQ(json_string(j, "case"), "synthetic");
  EXPECT_EQ(j.at("steps_done"), 4000);
  ASSERT_TRUE(j.contains("postprocess"));
  const Json& p = j.at("postprocess");
  EXPECT_NEAR(p.at("frequency_Hz").get<double>(), 25.0, 1e-6);
  EXPECT_NEAR(p.at("growth_rate_per_s").get<double>(), 0.0, 1e-6);
  const Json& lco = p.at("lco");
  EXPECT_NEAR(lco.at("amplitude").get<double>(), 4e-3, 1e-4 * 4e-3);  // parabolic peaks, 80 samples a cycle
  EXPECT_NEAR(lco.at("frequency_Hz").get<double>(), 25.0, 1e-4 * 25.0);
  EXPECT_EQ(json_string(p, "response"), "limit-cycle");
  EXPECT_TRUE(fs::exists(d / "envelope.csv"));
  std::ifstream csv(d / "response.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header.substr(0, 26), "response,growth_rate_per_s") << header;
  EXPECT_EQ(row.substr(0, 12), "limit-cycle,") << row;
  std::ifstream gp(d / "plot_labels.gp");
  std::string line;
  std::getline(gp, line);
  EXPECT_EQ(line, "case_title = 'synthetic'");
  // Run again: the members are replaced, not duplicated.
  ASSERT_EQ(run(std::string(AERO_POSTPROCESS) + " " + d.string()).first, 0);
  EXPECT_EQ(read_json_object((d / "summary.json").string()).size(), 4u);
  fs::remove_all(d);
}

TEST(PostprocessCli, MissingOrMalformedHistoryIsAClearErrorAndWritesNothing) {
  const fs::path d = fresh_dir();
  auto [rc, out] = run(std::string(AERO_POSTPROCESS) + " " + d.string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("history.csv: cannot be read"), std::string::npos) << out;
  std::ofstream(d / "history.csv") << "step,time_s,tip_uz_m\n1,0.1,0.2\n2,0.2\n";
  std::tie(rc, out) = run(std::string(AERO_POSTPROCESS) + " " + d.string());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("history.csv:3: 2 fields where the header has 3"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "envelope.csv"));
  std::tie(rc, out) = run(std::string(AERO_POSTPROCESS) + " " + d.string() + " --cycles");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("--cycles needs a value"), std::string::npos) << out;
  fs::remove_all(d);
}

// The options are parsed by CLI11 (cli/command_line.hpp) and converted strictly: a bad value is
// refused with the flag and the word in the message, the usage first, exit 2, nothing written.
TEST(PostprocessCli, BadOptionsAreRefusedWithAClearMessage) {
  const fs::path d = fresh_dir();
  write_cosine_history(d, 4e-3, 25.0, 5e-4, 400);
  const std::string pp = std::string(AERO_POSTPROCESS) + " " + d.string();
  const std::pair<const char*, const char*> cases[] = {
      {" --cycles 5abc", "postprocess: error: --cycles 5abc: not an integer"},
      {" --cycles 2.5", "postprocess: error: --cycles 2.5: not an integer"},
      {" --cycles 0", "postprocess: error: --cycles 0: give at least 1 cycle"},
      {" --max-samples 4", "postprocess: error: --max-samples 4: give at least 8 samples"},
      {" --settled-tolerance 0.02x", "postprocess: error: --settled-tolerance 0.02x: not a number"},
      {" --settled-tolerance inf", "postprocess: error: --settled-tolerance inf: not a finite number"},
      {" --window 0.1", "postprocess: error: --window needs 2 values"},
      {" --window 0.1 --cycles 3", "postprocess: error: --window needs 2 values"},
      {" --window 0.2 0.1", "postprocess: error: --window 0.2 0.1: T1 must be > T0"},
      {" --cycels 3", "postprocess: error: unknown flag --cycels (did you mean --cycles?)"},
      {" --signal --cycles 3", "postprocess: error: --signal needs a value (got the flag --cycles)"},
      {" extra", "postprocess: error: unexpected argument 'extra' (flags start with --)"},
  };
  for (const auto& [args, message] : cases) {
    const auto [rc, out] = run(pp + args);
    EXPECT_EQ(rc, 2) << args << "\n"
                     << out;
    EXPECT_EQ(out.rfind("usage: postprocess RUN_DIR", 0), 0u) << args << "\n"
                                                              << out;  // the usage first
    EXPECT_NE(out.find(message), std::string::npos) << args << "\n"
                                                    << out;
  }
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "envelope.csv"));
  // No run folder: the usage and what to give; --help lists the options on stdout, exit 0.
  auto [rc, out] = run(AERO_POSTPROCESS);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("postprocess: error: give the run folder: postprocess RUN_DIR [options]"), std::string::npos)
      << out;
  std::tie(rc, out) = run(std::string(AERO_POSTPROCESS) + " --help");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("--settled-tolerance X"), std::string::npos) << out;
  // The options that are given are used: a window named on the command line is the fit's.
  std::tie(rc, out) = run(pp + " --window 0.01 0.15 --cycles 3 --settled-tolerance 0.05 --max-samples 100");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("growth-rate fit over [0.01, "), std::string::npos) << out;
  EXPECT_NE(out.find("the window given (--window)"), std::string::npos) << out;
  EXPECT_NE(out.find("last 3 cycles"), std::string::npos) << out;
  fs::remove_all(d);
}

TEST(PostprocessCli, ScriptWritesThePlots) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed (scripts/setup.sh)";
  const fs::path d = fresh_dir();
  write_cosine_history(d, 4e-3, 25.0, 5e-4, 2000);
  const auto [rc, out] = run("AEROELASTIC_POSTPROCESS=" + std::string(AERO_POSTPROCESS) + " " +
                             std::string(AERO_SOURCE_DIR) + "/scripts/postprocess.sh " + d.string());
  ASSERT_EQ(rc, 0) << out;
  EXPECT_GT(fs::file_size(d / "history.png"), 1000u) << out;
  EXPECT_GT(fs::file_size(d / "subiterations.png"), 1000u) << out;
  EXPECT_NE(out.find("limit cycle: 4.000 +- 0.000 mm at 25.00 Hz (settled)"), std::string::npos) << out;
  fs::remove_all(d);
}

// A continuation (summary.json "continued_from", scripts/run.sh --continue-from): its history
// begins with the steps of the run it continued (here 2000 steps of another amplitude and
// frequency); the growth-rate window and the LCO figures come from the steps after K only.
TEST(PostprocessCli, AContinuationIsAnalysedOverTheStepsAfterItsStart) {
  const fs::path d = fresh_dir();
  const double dt = 5e-4;
  {
    std::ofstream o(d / "history.csv");
    o << "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,fluid_residual,"
         "newton_iterations\n";
    char line[256];
    for (int k = 1; k <= 4000; ++k) {
      const double t = k * dt;
      const bool after = k > 2000;
      std::snprintf(line, sizeof line, "%d,%.17g,0,0,%.17g,3,1,1e-10,1e-6,1e-5,6\n", k, t,
                    (after ? 4e-3 : 9e-3) * std::cos(2.0 * std::acos(-1.0) * (after ? 25.0 : 20.0) * t));
      o << line;
    }
  }
  std::ofstream(d / "summary.json") << "{\"case\": \"synthetic\", \"continued_from\": {\"run_dir\": \"/runs/old\", "
                                       "\"step\": 2000, \"dynamic_pressure_pa\": 13789.5}}\n";
  const auto [rc, out] = run(std::string(AERO_POSTPROCESS) + " " + d.string());
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("2000 samples of tip_uz_m, the steps after 2000 (the 2000 before are those of /runs/old"),
            std::string::npos)
      << out;
  const Json j = read_json_object((d / "summary.json").string());
  const Json& p = j.at("postprocess");
  EXPECT_EQ(p.at("analysed_from_step"), 2001);
  EXPECT_GE(p.at("window_start_s").get<double>(), 2001 * dt - 1e-12);
  EXPECT_NEAR(p.at("frequency_Hz").get<double>(), 25.0, 1e-6);
  EXPECT_NEAR(p.at("lco").at("amplitude").get<double>(), 4e-3, 1e-4 * 4e-3);
  EXPECT_EQ(j.at("continued_from").at("step"), 2000);  // the coupler's member kept
  std::ifstream gp(d / "plot_labels.gp");
  std::stringstream labels;
  labels << gp.rdbuf();
  EXPECT_NE(labels.str().find("continued_at_s = 1\n"), std::string::npos) << labels.str();
}
