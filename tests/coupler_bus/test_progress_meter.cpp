// The progress line (coupler_node/loop/progress_meter.hpp): step k of N, percent, elapsed and
// remaining wall time, tip amplitude; and progress.txt as RunOutputs writes it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "coupler_node/loop/progress_meter.hpp"
#include "coupler_node/loop/run_outputs.hpp"

using namespace aero::coupler;
namespace fs = std::filesystem;

TEST(ProgressMeter, RemainingTimeIsTheMeanRateOfThisLaunchTimesTheStepsLeft) {
  // Loop starts at 10 s (after 10 s of steady start); 2 s a step.
  ProgressMeter m(1, 100, 10.0);
  ProgressReport r{};
  for (int k = 1; k <= 25; ++k) r = m.update(k, 10.0 + 2.0 * k, 0.0);
  EXPECT_EQ(r.step, 25);
  EXPECT_EQ(r.total, 100);
  EXPECT_DOUBLE_EQ(r.percent, 25.0);
  EXPECT_DOUBLE_EQ(r.elapsed_s, 60.0);
  ASSERT_TRUE(r.have_estimate);
  EXPECT_DOUBLE_EQ(r.remaining_s, 75 * 2.0);
  // A restart from step 40: only the steps of this launch count.
  ProgressMeter restart(41, 100, 5.0);
  r = restart.update(41, 8.0, 0.0);
  r = restart.update(42, 11.0, 0.0);
  EXPECT_DOUBLE_EQ(r.remaining_s, 58 * 3.0);
  EXPECT_DOUBLE_EQ(r.percent, 42.0);
}

TEST(ProgressMeter, AmplitudeIsHalfThePeakToPeakOfTheLastHalfCycle) {
  // y = a(t) sin(2 pi f t) + offset, a growing linearly; 80 samples a period.
  const double f = 30.0, dt = 1.0 / (80 * f), offset = 1e-4;
  ProgressMeter m(1, 1000, 0.0);
  ProgressReport r{};
  double last_peak_amplitude = 0.0;
  for (int k = 1; k <= 400; ++k) {
    const double t = k * dt, a = 1e-3 * (1.0 + 10.0 * t);
    r = m.update(k, t, a * std::sin(2 * std::numbers::pi * f * t) + offset);
    if (k == 10) {  // before the first maximum: the largest |z| so far
      EXPECT_NEAR(r.tip_amplitude_m, std::abs(1e-3 * (1 + 10 * t) * std::sin(2 * std::numbers::pi * f * t)) + offset,
                  1e-12);
    }
  }
  // The last max at t = (4 + 1/4)/f... and min at (4 + 3/4)/f: 400 samples = 5 periods; the
  // last complete max/min pair is at periods 4.25 and 4.75 (offset cancels).
  const double a1 = 1e-3 * (1 + 10 * 4.25 / f), a2 = 1e-3 * (1 + 10 * 4.75 / f);
  last_peak_amplitude = 0.5 * (a1 + a2);
  EXPECT_NEAR(r.tip_amplitude_m, last_peak_amplitude, 2e-3 * last_peak_amplitude);  // sampling of the peaks
}

TEST(ProgressMeter, TextSaysStepOfTotalPercentTimesAndMillimetres) {
  ProgressReport r;
  r.step = 250;
  r.total = 1000;
  r.percent = 25.0;
  r.elapsed_s = 151.0;
  r.have_estimate = true;
  r.remaining_s = 453.4;
  r.tip_amplitude_m = 1.234e-3;
  EXPECT_EQ(progress_text(r), "step 250 of 1000 (25 %), 2 min 31 s elapsed, about 7 min 33 s left, tip amplitude 1.23 mm");
  r.have_estimate = false;
  r.elapsed_s = 4000.0;
  EXPECT_EQ(progress_text(r), "step 250 of 1000 (25 %), 1 h 06 min elapsed, time left not known yet, tip amplitude 1.23 mm");
  EXPECT_EQ(format_duration(59.4), "59 s");
  EXPECT_EQ(format_duration(3599.6), "1 h 00 min");
}

TEST(ProgressMeter, RunOutputsRewritesProgressTxtEveryStep) {
  const fs::path d = fs::temp_directory_path() / ("aero_progress_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  {
    RunOutputs out(d.string(), false, 1, 1000);
    double now = 3.0;
    out.start_progress(1, 4, [&] { return now; });
    for (int s = 1; s <= 2; ++s) {
      now += 1.5;
      StepRecord r;
      r.step = s;
      r.time_s = s * 1e-3;
      r.tip_displacement_m = Eigen::Vector3d(0.0, 0.0, 2e-3 * s);
      r.converged = true;
      out.on_step(r);
    }
  }
  std::ifstream f(d / "progress.txt");
  std::string line, rest;
  std::getline(f, line);
  EXPECT_FALSE(std::getline(f, rest)) << "one line";
  EXPECT_EQ(line, "step 2 of 4 (50 %), 6 s elapsed, about 3 s left, tip amplitude 4 mm");
  EXPECT_FALSE(fs::exists(d / "progress.txt.tmp"));
  fs::remove_all(d);
}
