// The wall-time breakdown of a coupled step (coupler_node/loop/step_timing.hpp) and the nodes'
// timing records (common/timing/timing_record.hpp): the split of each round trip into the node's
// reported work and transport, the critical path adding up to the step's wall time, and the
// record's text format. Synthetic figures; nothing is timed that could depend on the machine's load.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "coupler_node/loop/step_timing.hpp"
#include "coupler_node/loop/timing_outputs.hpp"
#include "common/timing/timing_record.hpp"

using namespace aero;
using namespace aero::coupler;

namespace {

timing::StageTimes record(std::initializer_list<std::pair<const char*, double>> items) {
  timing::StageTimes t;
  for (const auto& [k, v] : items) t.add(k, v);
  return t;
}

double critical_path(const StepTimingRow& r) {
  double s = 0.0;
  for (const TimingColumn& c : timing_columns())
    if (c.critical_path) s += r.*c.seconds;
  return s;
}

}  // namespace

TEST(TimingRecord, FormatsAndParsesBack) {
  const timing::StageTimes t = record({{"wait_s", 0.0125}, {"work_s", 0.5}, {"flow_s", 0.41}, {"factorizations", 2}});
  const std::string text = timing::format_record(t);
  EXPECT_EQ(text, "timing wait_s=0.0125 work_s=0.5 flow_s=0.41 factorizations=2");
  const auto back = timing::parse_record(text);
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->entries().size(), 4u);
  EXPECT_DOUBLE_EQ(back->get("flow_s"), 0.41);
  EXPECT_DOUBLE_EQ(back->get("factorizations"), 2.0);
  EXPECT_DOUBLE_EQ(back->get("absent_s"), 0.0);
}

TEST(TimingRecord, OtherMessagesAndMalformedRecordsAreNotRecords) {
  EXPECT_FALSE(timing::parse_record(""));
  EXPECT_FALSE(timing::parse_record("fluid: 20 steps committed"));
  EXPECT_FALSE(timing::parse_record("timings wait_s=1"));
  EXPECT_FALSE(timing::parse_record("timing wait_s=abc"));
  EXPECT_FALSE(timing::parse_record("timing wait_s"));
  EXPECT_FALSE(timing::parse_record("timing Wait_s=1"));
  EXPECT_FALSE(timing::parse_record("timing wait_s=nan"));
  const auto empty = timing::parse_record("timing");
  ASSERT_TRUE(empty.has_value());
  EXPECT_TRUE(empty->empty());
}

TEST(TimingRecord, NodeTimerReportsWaitThenWork) {
  timing::NodeTimer timer;
  timer.begin_wait();
  timer.work_started();
  timer.stage("grid_s", 0.25);
  timer.stage("grid_s", 0.5);
  const auto r = timing::parse_record(timer.record());
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->entries()[0].first, "wait_s");
  EXPECT_EQ(r->entries()[1].first, "work_s");
  EXPECT_DOUBLE_EQ(r->get("grid_s"), 0.75);
  EXPECT_GE(r->get("wait_s"), 0.0);
  // The stages belong to one command: the next record starts without them.
  EXPECT_FALSE(timing::parse_record(timer.record())->has("grid_s"));
}

TEST(StepTiming, SplitsEveryRoundTripIntoNodeWorkAndTransport) {
  // The row's wall time starts 2 s ago, so it is 2 s and a little.
  StepTimingLog log(timing::Clock::now() - std::chrono::seconds(2));
  log.fluid_exchange(0.30, record({{"wait_s", 0.12}, {"work_s", 0.25}, {"grid_s", 0.03}, {"flow_s", 0.20}}));
  log.structure_exchange(0.10,
                         record({{"wait_s", 0.31}, {"work_s", 0.09}, {"assembly_s", 0.04}, {"factorization_s", 0.03}, {"solve_s", 0.01}, {"factorizations", 1}}),
                         2);
  log.both_exchange(0.02, record({{"wait_s", 0.11}, {"work_s", 0.015}}), record({{"wait_s", 0.001}, {"work_s", 0.005}}));
  const StepTimingRow r = log.close_step(7, 1, 0.004);
  EXPECT_EQ(r.step, 7);
  EXPECT_DOUBLE_EQ(r.fluid_flow_s, 0.20);
  EXPECT_DOUBLE_EQ(r.fluid_grid_s, 0.03);
  EXPECT_NEAR(r.fluid_other_s, 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(r.structure_assembly_s, 0.04);
  EXPECT_DOUBLE_EQ(r.structure_factorization_s, 0.03);
  EXPECT_DOUBLE_EQ(r.structure_solve_s, 0.01);
  EXPECT_NEAR(r.structure_other_s, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(r.commit_s, 0.015);  // the longer of the two nodes' commits
  EXPECT_DOUBLE_EQ(r.mapping_s, 0.004);
  EXPECT_NEAR(r.transport_s, 0.05 + 0.01 + 0.005, 1e-15);
  EXPECT_NEAR(r.fluid_wait_s, 0.23, 1e-15);
  EXPECT_NEAR(r.structure_wait_s, 0.311, 1e-15);
  EXPECT_EQ(r.newton_iterations, 2);
  EXPECT_EQ(r.factorizations, 1);
  EXPECT_GE(r.wall_s, 2.0);
  EXPECT_NEAR(critical_path(r), r.wall_s, 1e-12);  // the coupler's share is the rest of the step
  EXPECT_NEAR(r.coupler_s, r.wall_s - 0.424, 1e-12);
}

TEST(StepTiming, ANodeWithoutARecordHasItsRoundTripUnitemised) {
  StepTimingLog log(timing::Clock::now());
  log.fluid_exchange(0.2, std::nullopt);
  log.structure_exchange(0.1, std::nullopt, 3);
  log.both_exchange(0.01, std::nullopt, record({{"wait_s", 0.0}, {"work_s", 0.002}}));
  const StepTimingRow r = log.close_step(1, 1, 0.0);
  EXPECT_DOUBLE_EQ(r.fluid_other_s, 0.2);
  EXPECT_DOUBLE_EQ(r.structure_other_s, 0.1);
  EXPECT_DOUBLE_EQ(r.commit_s, 0.01);
  EXPECT_DOUBLE_EQ(r.transport_s, 0.0);
  EXPECT_EQ(r.newton_iterations, 3);
  // A record whose work exceeds the round trip (clock granularity) is clipped to it.
  log.fluid_exchange(0.1, record({{"work_s", 0.2}, {"flow_s", 0.3}}));
  const StepTimingRow r2 = log.close_step(2, 1, 0.0);
  EXPECT_DOUBLE_EQ(r2.fluid_flow_s, 0.1);
  EXPECT_DOUBLE_EQ(r2.fluid_grid_s + r2.fluid_other_s + r2.transport_s, 0.0);
}

TEST(StepTiming, TotalsLeaveOutTheFirstStepOfALaunch) {
  StepTimingLog log(timing::Clock::now());
  log.fluid_exchange(1.0, std::nullopt);
  log.close_step(1, 3, 0.0);
  EXPECT_EQ(log.steps_in_totals(), 1);
  EXPECT_DOUBLE_EQ(log.totals().fluid_other_s, 1.0);
  for (int s = 2; s <= 4; ++s) {
    log.fluid_exchange(0.5, std::nullopt);
    log.close_step(s, 2, 0.001);
  }
  EXPECT_EQ(log.steps_in_totals(), 3);
  const StepTimingRow t = log.totals();
  EXPECT_DOUBLE_EQ(t.fluid_other_s, 1.5);
  EXPECT_EQ(t.subiterations, 6);
  EXPECT_DOUBLE_EQ(t.mapping_s, 0.003);
  const std::string table = timing_table(t, 3);
  EXPECT_NE(table.find("fluid other (pressure, copies)"), std::string::npos) << table;
  EXPECT_NE(table.find("    500.000"), std::string::npos) << table;
  EXPECT_NE(table.find("per subiteration"), std::string::npos) << table;
}

TEST(StepTiming, CsvHasOneLinePerStepAndRestartKeepsTheEarlierOnes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aero_test_step_timing";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  StepTimingRow row;
  {
    TimingCsv csv(dir.string());
    for (int s = 1; s <= 5; ++s) {
      row.step = s;
      row.wall_s = 0.5 * s;
      csv.write(row);
    }
  }
  {
    TimingCsv csv(dir.string(), 3);  // restart from step 3
    row.step = 4;
    row.wall_s = 9.0;
    csv.write(row);
  }
  std::ifstream in(dir / "timing.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, timing_csv_header());
  EXPECT_EQ(line.substr(0, 25), "step,wall_s,fluid_flow_s,");
  int n = 0, last = 0;
  double last_wall = 0.0;
  while (std::getline(in, line)) {
    ++n;
    last = std::stoi(line);
    last_wall = std::stod(line.substr(line.find(',') + 1));
  }
  EXPECT_EQ(n, 4);
  EXPECT_EQ(last, 4);
  EXPECT_DOUBLE_EQ(last_wall, 9.0);
  std::filesystem::remove_all(dir);
}

TEST(StepTiming, SummaryJsonHasMeansSharesAndCounts) {
  StepTimingRow sum;
  sum.wall_s = 4.0;
  sum.fluid_flow_s = 3.0;
  sum.subiterations = 8;
  sum.newton_iterations = 12;
  sum.factorizations = 2;
  const io::Json j = timing_summary_json(sum, 2);
  EXPECT_EQ(j.at("steps"), 2) << j;
  EXPECT_EQ(j.at("mean_per_step_s").at("wall_s"), 2.0) << j;
  EXPECT_EQ(j.at("mean_per_step_s").at("fluid_flow_s"), 1.5) << j;
  EXPECT_EQ(j.at("percent_of_step").at("fluid_flow_s"), 75.0) << j;
  EXPECT_EQ(j.at("subiterations_per_step"), 4.0) << j;
  EXPECT_EQ(j.at("newton_iterations_per_subiteration"), 1.5) << j;
  EXPECT_EQ(j.at("factorizations_per_subiteration"), 0.25) << j;
}
