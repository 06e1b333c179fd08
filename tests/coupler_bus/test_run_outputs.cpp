// The coupler's run-folder files: history.csv and iterations.log (loop/run_outputs.hpp), read
// back by the post-processor (postprocess/history_csv.hpp); summary.json (io/json_file.hpp)
// merged and written atomically.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <Eigen/Dense>

#include "coupler_node/loop/run_outputs.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "coupler_node/postprocess/response_report.hpp"
#include "common/io/json_file.hpp"

using namespace aero::coupler;
using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("aero_coupler_bus_" + std::to_string(::getpid()) + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const fs::path& p) {
  try {
    (void)read_history_csv(p.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunOutputs, HistoryRoundTripsExactlyAndIterationsLogHasOneLineASubiteration) {
  const fs::path d = fresh_dir();
  {
    RunOutputs out(d.string(), true, 1, 1000);
    for (int s = 1; s <= 3; ++s) {
      for (int k = 1; k <= s; ++k) {
        SubiterationRecord r{s, k, s * 0.1, {1e-3 / k, 0.1 / k}, k == s ? SubiterationDecision::kConverged : SubiterationDecision::kContinue, 1e-5, 7, 1e-9, 2};
        out.on_subiteration(r);
      }
      StepRecord r;
      r.step = s;
      r.time_s = s * 0.1;
      r.tip_displacement_m = Eigen::Vector3d(1.0 / 3.0, -2e-17, std::sqrt(2.0) * s);
      r.subiterations = s;
      r.converged = true;
      r.norms = {1e-3 / s, 0.1 / s};
      r.newton_iterations = 2 * s;
      r.fluid_iterations = 5 * s;
      out.on_step(r);
    }
  }
  const History h = read_history_csv((d / "history.csv").string());
  ASSERT_EQ(h.rows(), 3u);
  EXPECT_EQ(h.columns.size(), 12u);
  EXPECT_EQ(h.column("fluid_subiterations")[2], 15.0);
  EXPECT_EQ(h.column("tip_ux_m")[0], 1.0 / 3.0);  // 17 significant digits: exact
  EXPECT_EQ(h.column("tip_uy_m")[1], -2e-17);
  EXPECT_EQ(h.column("tip_uz_m")[2], std::sqrt(2.0) * 3);
  EXPECT_EQ(h.column("subiterations")[2], 3.0);
  EXPECT_EQ(h.column("newton_iterations")[1], 4.0);
  EXPECT_EQ(h.column("residual_rel")[1], 0.1 / 2);
  const std::string log = slurp(d / "iterations.log");
  int lines = 0;
  for (char c : log) lines += c == '\n';
  EXPECT_EQ(lines, 1 + (1 + 2 + 3));
  EXPECT_NE(log.find("3 3 0.30000000000000004 "), std::string::npos) << log;
  EXPECT_NE(log.find(" converged "), std::string::npos);
  fs::remove_all(d);
}

TEST(RunOutputs, MalformedHistoriesAreRefusedWithFileAndLine) {
  const fs::path d = fresh_dir();
  EXPECT_NE(error_of(d / "history.csv").find("cannot be read"), std::string::npos);
  std::ofstream(d / "empty.csv") << "";
  EXPECT_NE(error_of(d / "empty.csv").find("empty file"), std::string::npos);
  std::ofstream(d / "short.csv") << "step,time_s,tip_uz_m\n1,0.1,0.5\n2,0.2\n";
  EXPECT_NE(error_of(d / "short.csv").find("short.csv:3: 2 fields where the header has 3"), std::string::npos)
      << error_of(d / "short.csv");
  std::ofstream(d / "nan.csv") << "step,time_s,tip_uz_m\n1,0.1,nan\n";
  EXPECT_NE(error_of(d / "nan.csv").find("nan.csv:2: column 'tip_uz_m': 'nan' is not a finite number"),
            std::string::npos)
      << error_of(d / "nan.csv");
  std::ofstream(d / "word.csv") << "step,time_s\n1,0.1x\n";
  EXPECT_NE(error_of(d / "word.csv").find("'0.1x' is not a finite number"), std::string::npos);
  fs::remove_all(d);
}

TEST(SummaryJson, MergesMembersAndWritesAtomically) {
  const fs::path d = fresh_dir();
  const std::string path = (d / "summary.json").string();
  Json a;
  a["case"] = "delta \"wing\"\n";
  a["steps_done"] = 12;
  a["mean_subiterations"] = 3.25;
  a["bad"] = std::nan("");
  a["nested"] = Json::parse("{\"x\": [1, 2, {\"y\": \"}\"}]}");
  aero::io::write_json_atomic(path, a);
  Json b = read_json_object(path);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(json_string(b, "case"), "delta \"wing\"\n");
  EXPECT_TRUE(b.at("bad").is_null());  // JSON has no NaN
  EXPECT_EQ(b.at("mean_subiterations"), 3.25);
  EXPECT_EQ(b.at("nested").at("x").at(2).at("y"), "}");
  b["steps_done"] = 13;                          // replaced in place
  b["postprocess"] = Json::parse("{\"a\": 1}");  // added at the end
  aero::io::write_json_atomic(path, b);
  const Json c = read_json_object(path);
  EXPECT_EQ(std::next(c.begin())->get<int>(), 13);
  EXPECT_EQ(std::next(c.begin()).key(), "steps_done");
  EXPECT_EQ(std::prev(c.end()).key(), "postprocess");
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "temporary file left: " << e.path();
  // Malformed text is refused naming what was read and where.
  for (const std::string bad : {"", "[1]", "{\"a\" 1}", "{\"a\": 1,}", "{\"a\": \"x}", "{\"a\": 1} x"}) {
    try {
      (void)aero::io::parse_json_object(bad, "t.json");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("t.json: not a JSON object (", 0), 0u) << e.what();
      if (bad != "[1]") {
        EXPECT_NE(std::string(e.what()).find("at line 1, column "), std::string::npos) << e.what();
      }
    }
  }
  try {
    (void)aero::io::parse_json_object("[1]", "t.json");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.json: not a JSON object (the text is an array)");
  }
  try {
    (void)read_json_object((d / "missing.json").string());
    ADD_FAILURE() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (d / "missing.json").string() + ": cannot be read");
  }
  fs::remove_all(d);
}
