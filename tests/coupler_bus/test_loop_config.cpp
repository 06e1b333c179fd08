// [coupler] keys of the coupling scheme (common/config/coupler_section.cpp) and their mapping to
// the loop's options (coupler_node/loop/loop_config.cpp): values reach the loop, bad values are
// refused naming the key and the allowed values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/config/case_config.hpp"
#include "coupler_node/loop/loop_config.hpp"

using namespace aero;

namespace {

const std::string kCase = R"([case]
name = "t"
dynamic_pressure_psi = 2.0

[coupler]
mode = "coupled"
acceleration = "aitken"
relaxation = 0.25
relative_tolerance = 1e-6
absolute_tolerance_m = 0.0
on_max_subiterations = "stop"
min_subiterations = 2
max_subiterations = 7
predictor_order = 2
checkpoint_interval = 5
mapping = "tps"
)";

std::string write_case(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto p = std::filesystem::temp_directory_path() /
                 ("aero_loopcfg_" + std::to_string(::getpid()) + "_" + info->name() + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    (void)config::load_case_config(write_case(kCase), overrides);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CouplerConfig, SchemeKeysReachTheLoopOptions) {
  const config::CaseConfig cfg = config::load_case_config(write_case(kCase), {});
  EXPECT_EQ(cfg.coupler.mode, "coupled");
  const coupler::LoopOptions o = coupler::loop_options(cfg.coupler);
  EXPECT_EQ(o.acceleration, coupler::AccelerationKind::kAitken);
  EXPECT_EQ(o.relaxation, 0.25);
  EXPECT_EQ(o.criterion.relative_tolerance, 1e-6);
  EXPECT_EQ(o.criterion.absolute_tolerance_m, 0.0);
  EXPECT_EQ(o.criterion.min_subiterations, 2);
  EXPECT_EQ(o.criterion.max_subiterations, 7);
  EXPECT_EQ(o.on_max, coupler::OnMaxSubiterations::kStop);
  EXPECT_EQ(o.predictor_order, 2);
  EXPECT_EQ(o.checkpoint_interval, 5);
  EXPECT_EQ(coupler::mapping_options(cfg.coupler).method, coupler::MappingMethod::kThinPlateSpline);
  EXPECT_NO_THROW(o.criterion.validate());
}

// A case that names no mode is the aeroelastic run; the transport check (no physics) only when named.
TEST(CouplerConfig, DefaultModeIsCoupledAndTheTransportCheckMustBeNamed) {
  const std::string f = write_case("[case]\nname = \"t\"\ndynamic_pressure_psi = 2.0\n");
  const config::CaseConfig cfg = config::load_case_config(f, {});
  EXPECT_EQ(cfg.coupler.mode, "coupled");
  // Aitken is the default acceleration: on the delta-wing cases IQN-ILS with reused steps costs more
  // or diverges (docs/results.md, "Coupling acceleration on the real case").
  EXPECT_EQ(cfg.coupler.acceleration, "aitken");
  EXPECT_EQ(config::load_case_config(f, {"coupler.mode=\"transport-check\""}).coupler.mode, "transport-check");
}

TEST(CouplerConfig, BadValuesAreRefusedNamingTheKey) {
  const std::string acc = error_of({"coupler.acceleration=\"iqn\""});
  EXPECT_NE(acc.find("[coupler] acceleration"), std::string::npos) << acc;
  EXPECT_NE(acc.find("iqn-ils"), std::string::npos) << acc;
  const std::string tol = error_of({"coupler.relative_tolerance=0.0"});
  EXPECT_NE(tol.find("both 0"), std::string::npos) << tol;
  EXPECT_NE(error_of({"coupler.on_max_subiterations=\"warn\""}).find("on_max_subiterations"), std::string::npos);
  EXPECT_NE(error_of({"coupler.relaxation=0.0"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of({"coupler.predictor_order=3"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of({"coupler.mode=\"coupling\""}).find("transport-check"), std::string::npos);
  const std::string pu = error_of({"coupler.pu_points_per_patch=5"});
  EXPECT_NE(pu.find("pu_points_per_patch"), std::string::npos) << pu;
  EXPECT_NE(pu.find("out of range"), std::string::npos) << pu;
  EXPECT_NE(error_of({"coupler.mapping=\"rbf\""}).find("partition-of-unity"), std::string::npos);
}

TEST(CouplerConfig, PartitionOfUnityKeysReachTheMappingOptions) {
  const config::CaseConfig cfg = config::load_case_config(
      write_case(kCase), {"coupler.mapping=\"partition-of-unity\"", "coupler.pu_points_per_patch=25"});
  const coupler::MappingOptions m = coupler::mapping_options(cfg.coupler);
  EXPECT_EQ(m.method, coupler::MappingMethod::kPartitionOfUnity);
  EXPECT_EQ(m.partition_of_unity.points_per_patch, 25);
}

// [coupler] restart_step: a restarted run has the configuration hash of the run it continues
// (the checkpoints carry that hash), also when it reads the run folder's resolved
// configuration (scripts/run.sh --restart); any other change still changes the hash.
TEST(CouplerConfig, RestartStepIsNotPartOfTheHashAndTheResolvedFileHashesTheSame) {
  const std::string f = write_case(kCase);
  const config::CaseConfig a = config::load_case_config(f, {"coupler.steps=30"});
  const config::CaseConfig b = config::load_case_config(f, {"coupler.steps=30", "coupler.restart_step=20"});
  EXPECT_EQ(b.coupler.restart_step, 20);
  EXPECT_EQ(a.hash_hex(), b.hash_hex());
  EXPECT_NE(b.resolved_toml.find("restart_step = 20\n"), std::string::npos);
  EXPECT_NE(config::load_case_config(f, {"coupler.steps=30", "coupler.relaxation=0.3"}).hash, a.hash);
  const auto resolved = std::filesystem::path(f).replace_extension(".resolved.toml");
  config::write_resolved_config(a, resolved.string());
  const config::CaseConfig c = config::load_case_config(resolved.string(), {"coupler.restart_step=10"});
  EXPECT_EQ(c.hash_hex(), a.hash_hex());
  std::filesystem::remove(resolved);
  try {
    (void)config::load_case_config(f, {"coupler.steps=30", "coupler.restart_step=31"});
    ADD_FAILURE() << "restart_step > steps accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("restart_step (31) is after the last step, steps = 30"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(f);
}
