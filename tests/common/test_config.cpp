// Case-file reading: valid files, and the error message for each kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/config/case_config.hpp"
#include "common/config/case_section.hpp"
#include "common/units.hpp"

using aero::config::ConfigError;
using aero::config::load_case_config;

namespace {

const std::string kValid = R"([case]
name = "t"
dynamic_pressure_psi = 2.0
mach = 0.87

[fluid]
grid_points = [41, 31, 45]

[structure]
model = "von-karman"

[coupler]
steps = 3
dt_s = 0.001
)";

class CaseFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("aero_cfg_" + std::to_string(::getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    path_ = (dir / "case.toml").string();
    std::ofstream(path_) << text;
    return path_;
  }
  /// The message of the ConfigError that loading `text` throws ("" if none).
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      load_case_config(write(text), overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::string path_;
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

}  // namespace

TEST_F(CaseFile, ValidFileResolvesDefaultsAndConvertsPsiOnce) {
  const auto cfg = load_case_config(write(kValid));
  EXPECT_EQ(cfg.case_.name, "t");
  EXPECT_DOUBLE_EQ(cfg.case_.dynamic_pressure_pa, 2.0 * aero::units::pa_per_psi);
  EXPECT_EQ(cfg.structure.model, "von-karman");
  EXPECT_EQ(cfg.coupler.steps, 3);
  EXPECT_EQ(cfg.fluid.grid_points[2], 45);
  // Default filled in and echoed in the resolved configuration.
  EXPECT_DOUBLE_EQ(cfg.case_.static_temperature_k, 270.0);
  EXPECT_NE(cfg.resolved_toml.find("static_temperature_k = 270.0"), std::string::npos) << cfg.resolved_toml;
  EXPECT_NE(cfg.resolved_toml.find("[coupler]"), std::string::npos);
}

TEST_F(CaseFile, FreeStreamFromMachTemperatureAndDynamicPressure) {
  // Case data (docs/references.md, working values): T = 270 K gives a = 329 m/s and U = 286 m/s at M = 0.87;
  // p = q / (0.7 M^2). It quotes 3 digits and truncates U (0.87 x 329.4 = 286.6), so
  // compare to within one unit of the last quoted digit, and check the formulas exactly.
  const auto c = load_case_config(write(kValid)).case_;
  EXPECT_NEAR(c.speed_of_sound_m_s(), 329.0, 1.0);
  EXPECT_NEAR(c.velocity_m_s(), 286.0, 1.0);
  EXPECT_NEAR(c.speed_of_sound_m_s(), std::sqrt(1.4 * 287.05 * 270.0), 1e-12);
  EXPECT_NEAR(c.velocity_m_s(), 0.87 * c.speed_of_sound_m_s(), 1e-12);
  EXPECT_NEAR(c.static_pressure_pa(), c.dynamic_pressure_pa / (0.7 * 0.87 * 0.87), 1e-9);
  EXPECT_NEAR(0.5 * c.density_kg_m3() * c.velocity_m_s() * c.velocity_m_s(), c.dynamic_pressure_pa,
              1e-9 * c.dynamic_pressure_pa);
}

TEST_F(CaseFile, TheShippedCaseFilesAreValid) {
  for (const auto& e : std::filesystem::directory_iterator(std::string(AEROELASTIC_SOURCE_DIR) + "/configs")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(load_case_config(e.path().string())) << e.path();
  }
}

TEST_F(CaseFile, MissingRequiredKeyIsNamed) {
  const auto msg = error_of(replace(kValid, "name = \"t\"\n", ""));
  EXPECT_NE(msg.find("[case] name"), std::string::npos) << msg;
  EXPECT_NE(msg.find("required key is missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path_), std::string::npos) << msg;
}

TEST_F(CaseFile, MisspeltKeyGetsDidYouMeanWithLine) {
  const auto msg = error_of(replace(kValid, "mach = 0.87", "mahc = 0.87"));
  EXPECT_NE(msg.find(path_ + ":4: [case] mahc: unknown key (did you mean 'mach'?)"), std::string::npos) << msg;
}

TEST_F(CaseFile, MisspeltSectionGetsDidYouMean) {
  const auto msg = error_of(replace(kValid, "[structure]", "[structur]"));
  EXPECT_NE(msg.find("unknown top-level key or section 'structur' (did you mean [structure]?)"), std::string::npos)
      << msg;
}

TEST_F(CaseFile, OutOfRangeValueNamesRangeAndValue) {
  const auto msg = error_of(replace(kValid, "dt_s = 0.001", "dt_s = -0.001"));
  EXPECT_NE(msg.find(":14: [coupler] dt_s: value -0.001 is out of range: it must lie in (0, inf)"), std::string::npos)
      << msg;
}

TEST_F(CaseFile, WrongTypeIsNamed) {
  const auto msg = error_of(replace(kValid, "steps = 3", "steps = \"three\""));
  EXPECT_NE(msg.find("[coupler] steps: expected an integer, got a string \"three\""), std::string::npos) << msg;
}

TEST_F(CaseFile, BadChoiceListsTheChoices) {
  const auto msg = error_of(replace(kValid, "\"von-karman\"", "\"vonkarman\""));
  EXPECT_NE(msg.find("[structure] model: value \"vonkarman\" is not one of \"corotational\", \"von-karman\", "
                     "\"linear\" (did you mean \"von-karman\"?)"),
            std::string::npos)
      << msg;
}

TEST_F(CaseFile, BothOrNeitherDynamicPressureIsAnError) {
  auto msg = error_of(replace(kValid, "dynamic_pressure_psi = 2.0\n", ""));
  EXPECT_NE(msg.find("give exactly one of dynamic_pressure_pa [Pa] or dynamic_pressure_psi [psi]"), std::string::npos)
      << msg;
  msg = error_of(replace(kValid, "dynamic_pressure_psi = 2.0\n", "dynamic_pressure_psi = 2.0\ndynamic_pressure_pa = 1.0\n"));
  EXPECT_NE(msg.find("give exactly one of"), std::string::npos) << msg;
}

TEST_F(CaseFile, SyntaxErrorGivesLineAndColumn) {
  const auto msg = error_of(replace(kValid, "steps = 3", "steps = = 3"));
  EXPECT_NE(msg.find(":13:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
}

TEST_F(CaseFile, MissingFileIsNamed) {
  try {
    load_case_config("/nonexistent/case.toml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.toml: case file not found"), std::string::npos) << e.what();
  }
}

TEST_F(CaseFile, OverridesAreValidatedLikeFileKeys) {
  const auto cfg = load_case_config(write(kValid), {"case.dynamic_pressure_psi=4.5", "structure.model=linear"});
  EXPECT_DOUBLE_EQ(cfg.case_.dynamic_pressure_pa, 4.5 * aero::units::pa_per_psi);
  EXPECT_EQ(cfg.structure.model, "linear");
  EXPECT_NE(error_of(kValid, {"coupler.stepz=4"}).find("[coupler] stepz: unknown key (did you mean 'steps'?)"),
            std::string::npos);
  EXPECT_NE(error_of(kValid, {"coupler.steps=-1"}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of(kValid, {"fluidd.x=1"}).find("unknown section [fluidd] (did you mean 'fluid'?)"),
            std::string::npos);
  EXPECT_NE(error_of(kValid, {"no_equals_sign"}).find("expected section.key=value"), std::string::npos);
}

TEST_F(CaseFile, HashIsEqualForEqualResolvedConfigsAndDiffersOtherwise) {
  const auto a = load_case_config(write(kValid));
  // The same values written differently (an explicit default, comments) hash the same.
  const auto b = load_case_config(write("# comment\n" + replace(kValid, "mach = 0.87", "mach = 0.87\nalpha_deg = 0")));
  EXPECT_EQ(a.hash, b.hash);
  const auto c = load_case_config(write(kValid), {"case.mach=0.8"});
  EXPECT_NE(a.hash, c.hash);
  EXPECT_EQ(a.hash_hex().size(), 16u);
}

TEST_F(CaseFile, ResolvedConfigIsWrittenAndReadsBackToTheSameHash) {
  const auto a = load_case_config(write(kValid));
  const std::string out = path_ + ".resolved.toml";
  aero::config::write_resolved_config(a, out);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  const auto b = load_case_config(out);
  EXPECT_EQ(a.hash, b.hash);
}

TEST_F(CaseFile, InfinityAndNanPassNoRange) {
  // "(0, inf)" means every positive finite number: inf and nan are refused wherever they appear.
  EXPECT_NE(error_of(kValid, {"case.dynamic_pressure_psi=inf"}).find("[case] dynamic_pressure_psi: value inf is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(kValid, {"case.static_temperature_k=nan"}).find("is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kValid, {"coupler.node_timeout_s=inf"}).find("[coupler] node_timeout_s: value inf is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(kValid, {"structure.damping_ratios=[0.01, nan]", "structure.damping_frequencies_hz=[1, 2]"})
                .find("[structure] damping_ratios: value nan is not a finite number"),
            std::string::npos);
  // Finite inputs whose free stream is not finite.
  EXPECT_NE(error_of(kValid, {"case.dynamic_pressure_psi=1e305", "case.mach=0.05"}).find("the free stream it gives is not finite"),
            std::string::npos);
}

TEST_F(CaseFile, MachBelowTheSchemesRangeIsRefused) {
  const std::string msg = error_of(kValid, {"case.mach=1e-300"});
  EXPECT_NE(msg.find("[case] mach: value 1e-300 is out of range: it must lie in [0.05, 10)"), std::string::npos) << msg;
}

TEST_F(CaseFile, CaseNamesAreOneLineOfBoundedLength) {
  EXPECT_NE(error_of(replace(kValid, "name = \"t\"", "name = \"" + std::string(70000, 'x') + "\"")).find("the case name has 70000 characters: give 1 to 128"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kValid, "name = \"t\"", "name = \"a\\nb\"")).find("control character"), std::string::npos);
  EXPECT_NE(error_of(replace(kValid, "name = \"t\"", "name = \"\"")).find("the case name has 0 characters"), std::string::npos);
  // A name that is legal but not a folder name: kept as it is, folders use run_folder_name().
  const auto cfg = load_case_config(write(replace(kValid, "name = \"t\"", "name = \"../../escape \\\"x\\\"\"")));
  EXPECT_EQ(cfg.case_.name, "../../escape \"x\"");
  EXPECT_EQ(aero::config::run_folder_name(cfg.case_.name), "_._.._escape__x_");
  EXPECT_EQ(aero::config::run_folder_name(".."), "_.");
  EXPECT_EQ(aero::config::run_folder_name("delta_wing-coarse.2"), "delta_wing-coarse.2");
}

TEST_F(CaseFile, OverrideWithALineBreakIsRefused) {
  EXPECT_NE(error_of(kValid, {"case.mach=0.8\ncoupler.steps = 9"}).find("the value contains a control character"),
            std::string::npos);
  EXPECT_NE(error_of(kValid, {"case.=1"}).find("the key is empty"), std::string::npos);
  // A list where one number is wanted is a string, refused by the key's type.
  EXPECT_NE(error_of(kValid, {"case.mach=0.5,0.9"}).find("expected a number, got a string \"0.5,0.9\""), std::string::npos);
}

TEST_F(CaseFile, ResolvedConfigEscapesControlCharactersInStrings) {
  const auto cfg = load_case_config(write(kValid), {"fluid.grid_file=\"a\\tb\""});
  EXPECT_NE(cfg.resolved_toml.find("grid_file = \"a\\u0009b\""), std::string::npos) << cfg.resolved_toml;
}

TEST(EditDistance, KnownValues) {
  EXPECT_EQ(aero::config::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(aero::config::edit_distance("", "abc"), 3u);
  EXPECT_EQ(aero::config::closest_match("mahc", {"mach", "alpha_deg"}), "mach");
  EXPECT_EQ(aero::config::closest_match("zzzzzzzz", {"mach", "alpha_deg"}), "");
}

TEST_F(CaseFile, SubiterationMethodAndKrylovDimensionAreReadAndChecked) {
  // [fluid] subiteration_method (factored | gmres) and krylov_dimension [1, 50] (docs/fluid.md).
  const auto def = load_case_config(write(kValid));
  EXPECT_EQ(def.fluid.subiteration_method, "factored");
  EXPECT_EQ(def.fluid.krylov_dimension, 5);
  const auto cfg = load_case_config(
      write(replace(kValid, "grid_points = [41, 31, 45]", "grid_points = [41, 31, 45]\nsubiteration_method = \"gmres\"\nkrylov_dimension = 8")));
  EXPECT_EQ(cfg.fluid.subiteration_method, "gmres");
  EXPECT_EQ(cfg.fluid.krylov_dimension, 8);
  const auto bad = error_of(replace(kValid, "grid_points = [41, 31, 45]", "grid_points = [41, 31, 45]\nsubiteration_method = \"krylov\""));
  EXPECT_NE(bad.find("[fluid] subiteration_method: value \"krylov\" is not one of \"factored\", \"gmres\""), std::string::npos) << bad;
  const auto range = error_of(replace(kValid, "grid_points = [41, 31, 45]", "grid_points = [41, 31, 45]\nkrylov_dimension = 0"));
  EXPECT_NE(range.find("[fluid] krylov_dimension: value 0 is out of range"), std::string::npos) << range;
}

TEST_F(CaseFile, SpectralRadiusBelongsToGeneralizedAlpha) {
  // [structure] spectral_radius_infinity is the generalized-alpha scheme's: another value than the
  // default with average-acceleration Newmark is refused (it would be ignored); with
  // generalized-alpha it is read, and a resolved file (every key, the default included) passes.
  EXPECT_NE(error_of(kValid, {"structure.spectral_radius_infinity=0.7"})
                .find("spectral_radius_infinity belongs to time_integration = \"generalized-alpha\""),
            std::string::npos);
  EXPECT_EQ(error_of(kValid, {"structure.spectral_radius_infinity=0.7", "structure.time_integration=\"generalized-alpha\""}), "");
  EXPECT_NE(error_of(kValid, {"structure.time_integration=\"hht\""}).find("[structure] time_integration"), std::string::npos);
  EXPECT_NE(error_of(kValid, {"structure.spectral_radius_infinity=1.5", "structure.time_integration=\"generalized-alpha\""})
                .find("[structure] spectral_radius_infinity"),
            std::string::npos);
}
