// The record of the restart keys kept with the checkpoints (config/restart_record.hpp): a
// checkpoint refused for another restart hash is told which keys differ (from the record, or
// from a resolved configuration of a folder written before the record, when it hashes to the
// checkpoint's restart hash), and a key added since the checkpoint was written continues the
// run only when it is declared Restart::fixed_default_as_before and left at its default.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/config/case_config.hpp"
#include "common/config/restart_record.hpp"

using namespace aero::config;
namespace fs = std::filesystem;

namespace {

const std::string kCase = AEROELASTIC_SOURCE_DIR "/configs/delta_wing_coarse.toml";

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_restart_record_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// `record` without the line of `key` ("section.key"), as a run before the key was added wrote it.
std::string without(const std::string& record, const std::string& key) {
  std::istringstream in(record);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind(key + " = ", 0) != 0) out += line + "\n";
  return out;
}

/// Writes `record` as the run folder's record of its hash; returns the hash.
std::string plant_record(const fs::path& dir, const std::string& record) {
  const std::string h = hex16(fnv1a64(record));
  fs::create_directories(dir / "checkpoints");
  std::ofstream(restart_record_path(dir.string(), h)) << record;
  return h;
}

}  // namespace

TEST(RestartRecord, IsWrittenOnceUnderItsHashWithTheKeysOfTheHash) {
  const fs::path dir = fresh_dir("write");
  const CaseConfig c = load_case_config(kCase);
  write_restart_record(c, dir.string());
  const std::string path = restart_record_path(dir.string(), c.restart_hash_hex());
  ASSERT_TRUE(fs::exists(path));
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  EXPECT_EQ(s.str(), c.restart_record);
  EXPECT_EQ(hex16(fnv1a64(s.str())), c.restart_hash_hex());
  EXPECT_NE(c.restart_record.find("coupler.dt_s = "), std::string::npos);
  EXPECT_EQ(c.restart_record.find("coupler.steps = "), std::string::npos) << "a key that may change on a restart";
  EXPECT_TRUE(judge_restart_hash(c, dir.string(), c.restart_hash_hex()).accepted);
  fs::remove_all(dir);
}

TEST(RestartRecord, AnotherValueIsRefusedNamingTheKeyAndBothValues) {
  const fs::path dir = fresh_dir("value");
  const CaseConfig then = load_case_config(kCase);
  write_restart_record(then, dir.string());
  const CaseConfig now = load_case_config(kCase, {"case.dynamic_pressure_psi=4.0", "coupler.steps=77"});
  const OtherRestartHash j = judge_restart_hash(now, dir.string(), then.restart_hash_hex());
  EXPECT_FALSE(j.accepted);
  const std::string q_then = then.restart_record.substr(then.restart_record.find("case.dynamic_pressure_psi = ") + 28);
  EXPECT_NE(j.why.find("case.dynamic_pressure_psi (" + q_then.substr(0, q_then.find('\n')) + " then, 4.0 now)"),
            std::string::npos)
      << j.why;
  EXPECT_EQ(j.why.find("coupler.steps"), std::string::npos) << j.why;  // it may change
  EXPECT_NE(j.why.find(restart_record_path(dir.string(), then.restart_hash_hex())), std::string::npos) << j.why;
  fs::remove_all(dir);
}

TEST(RestartRecord, AFolderWithoutTheRecordIsReadFromTheResolvedConfigurationThatHashesToIt) {
  const fs::path dir = fresh_dir("resolved");
  const CaseConfig then = load_case_config(kCase);
  // A later launch's resolved configuration (another q) is not the one that wrote the checkpoint.
  write_resolved_config(load_case_config(kCase, {"case.dynamic_pressure_psi=3.0"}),
                        (dir / "coupler_node.resolved.toml").string());
  write_resolved_config(then, (dir / "restart-50.case.toml").string());
  const CaseConfig now = load_case_config(kCase, {"coupler.dt_s=2.0e-4"});
  const OtherRestartHash j = judge_restart_hash(now, dir.string(), then.restart_hash_hex());
  EXPECT_FALSE(j.accepted);
  EXPECT_NE(j.why.find("coupler.dt_s (0.0004"), std::string::npos) << j.why;  // the case file's 4e-4 s
  EXPECT_NE(j.why.find(" then, 0.0002"), std::string::npos) << j.why;
  EXPECT_NE(j.why.find("restart-50.case.toml"), std::string::npos) << j.why;
  EXPECT_EQ(j.why.find("dynamic_pressure_psi"), std::string::npos) << j.why;
  // A key that may change on a restart now but entered the hash when the folder was written
  // ([fluid] forced_periods did, in the folders of the morning's version): found with it taken
  // as fixed.
  ASSERT_TRUE(may_change_on_restart("fluid", "forced_periods"));
  std::string with_periods, section;
  {
    std::istringstream in(then.resolved_toml);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.front() == '[') section = line.substr(1, line.size() - 2);
      const auto eq = line.find(" = ");
      if (eq == std::string::npos || line[0] == '#') continue;
      const std::string key = line.substr(0, eq);
      if (!may_change_on_restart(section, key) || (section == "fluid" && key == "forced_periods"))
        with_periods += section + "." + line + "\n";
    }
  }
  const std::string h_periods = hex16(fnv1a64(with_periods));
  const OtherRestartHash older = judge_restart_hash(now, dir.string(), h_periods);
  EXPECT_FALSE(older.accepted);
  EXPECT_NE(older.why.find("coupler.dt_s (0.0004"), std::string::npos) << older.why;
  EXPECT_NE(older.why.find("restart-50.case.toml"), std::string::npos) << older.why;
  EXPECT_EQ(older.why.find("forced_periods"), std::string::npos) << older.why;  // it may change now
  // No record and no file of that hash: said so, nothing named.
  fs::remove(dir / "restart-50.case.toml");
  const OtherRestartHash none = judge_restart_hash(now, dir.string(), then.restart_hash_hex());
  EXPECT_FALSE(none.accepted);
  EXPECT_NE(none.why.find("no record of the keys of restart hash " + then.restart_hash_hex()), std::string::npos)
      << none.why;
  fs::remove_all(dir);
}

TEST(RestartRecord, AKeyAddedSinceContinuesOnlyWhenDeclaredDefaultAsBeforeAndLeftAtItsDefault) {
  const fs::path dir = fresh_dir("added");
  const CaseConfig now = load_case_config(kCase);
  // [structure] time_integration and spectral_radius_infinity came with generalized-alpha; their
  // defaults (average-acceleration Newmark, rho_inf unused) are what the structure did before.
  ASSERT_TRUE(restart_default_as_before("structure", "time_integration"));
  ASSERT_TRUE(restart_default_as_before("structure", "spectral_radius_infinity"));
  const std::string before = without(without(now.restart_record, "structure.time_integration"),
                                     "structure.spectral_radius_infinity");
  ASSERT_NE(before, now.restart_record);
  const std::string h = plant_record(dir, before);
  const OtherRestartHash ok = judge_restart_hash(now, dir.string(), h);
  EXPECT_TRUE(ok.accepted) << ok.why;
  EXPECT_NE(ok.why.find("written before structure.time_integration; structure.spectral_radius_infinity were added"),
            std::string::npos)
      << ok.why;
  // Not left at its default: refused, named.
  const CaseConfig ga = load_case_config(kCase, {"structure.time_integration=\"generalized-alpha\""});
  const OtherRestartHash no = judge_restart_hash(ga, dir.string(), h);
  EXPECT_FALSE(no.accepted);
  EXPECT_NE(no.why.find("structure.time_integration (not a key when the checkpoint was written: added since; "
                        "\"generalized-alpha\" now, not left at its default)"),
            std::string::npos)
      << no.why;
  // Given in the case with the default's value: not "left at its default" (refused; the rule
  // is what the run was told, not a comparison of values).
  const CaseConfig given = load_case_config(kCase, {"structure.time_integration=\"newmark\""});
  EXPECT_FALSE(judge_restart_hash(given, dir.string(), h).accepted);
  // A key added since without the promise: refused, named.
  ASSERT_FALSE(restart_default_as_before("coupler", "acceleration"));
  const std::string h2 = plant_record(dir, without(now.restart_record, "coupler.acceleration"));
  const OtherRestartHash plain = judge_restart_hash(now, dir.string(), h2);
  EXPECT_FALSE(plain.accepted);
  EXPECT_NE(plain.why.find("coupler.acceleration (not a key when the checkpoint was written: added since; "),
            std::string::npos)
      << plain.why;
  // A key of the checkpoint's run that this version does not have: refused, named.
  const std::string h3 = plant_record(dir, now.restart_record + "fluid.retired_knob = 3\n");
  const OtherRestartHash removed = judge_restart_hash(now, dir.string(), h3);
  EXPECT_FALSE(removed.accepted);
  EXPECT_NE(removed.why.find("fluid.retired_knob (3 then; not a key of this version: removed or renamed since)"),
            std::string::npos)
      << removed.why;
  fs::remove_all(dir);
}

// A continuation ([coupler] continued_from, continued_from_step; scripts/run.sh --continue-from):
// at its start (restart_step = continued_from_step) the keys declared
// Restart::may_change_on_continuation -- the dynamic pressure -- may differ from the checkpoint's
// record, in either unit; any other difference is refused naming the key, and a plain restart, or a
// later restart of the continued run from a step of its own, keeps the plain rule.
TEST(RestartRecord, AContinuationMayChangeTheDynamicPressureOnlyAndOnlyAtItsStart) {
  const fs::path dir = fresh_dir("continuation");
  const CaseConfig then = load_case_config(kCase);
  write_restart_record(then, dir.string());
  const std::string h = then.restart_hash_hex();
  const std::vector<std::string> start = {"coupler.restart_step=40", "coupler.continued_from=\"/runs/old\"",
                                          "coupler.continued_from_step=40"};
  const auto with = [&](std::vector<std::string> v, std::initializer_list<std::string> more) {
    v.insert(v.end(), more);
    return v;
  };
  ASSERT_TRUE(may_change_on_continuation("case", "dynamic_pressure_psi"));
  ASSERT_TRUE(may_change_on_continuation("case", "dynamic_pressure_pa"));
  EXPECT_FALSE(may_change_on_continuation("coupler", "dt_s"));
  EXPECT_FALSE(may_change_on_restart("case", "dynamic_pressure_psi")) << "it enters the restart hash";

  // The continuation's start at another q: accepted, the key and both values named.
  const CaseConfig q3 = load_case_config(kCase, with(start, {"case.dynamic_pressure_psi=3.0"}));
  ASSERT_TRUE(is_continuation_start(q3));
  EXPECT_NE(q3.restart_hash_hex(), h);
  const OtherRestartHash ok = judge_restart_hash(q3, dir.string(), h);
  EXPECT_TRUE(ok.accepted) << ok.why;
  ASSERT_EQ(ok.continued.size(), 1u) << ok.why;
  EXPECT_EQ(ok.continued[0].key, "case.dynamic_pressure_psi");
  EXPECT_EQ(ok.continued[0].now, "3.0");
  EXPECT_FALSE(ok.continued[0].then.empty());
  EXPECT_NE(ok.why.find("a continuation ([coupler] continued_from_step = 40)"), std::string::npos) << ok.why;
  EXPECT_NE(ok.why.find("case.dynamic_pressure_psi ("), std::string::npos) << ok.why;

  // The same q in Pa (the record has it in psi): accepted, both keys reported.
  {
    std::string text = then.resolved_toml;
    const auto at = text.find("dynamic_pressure_psi = ");
    text.replace(at, text.find('\n', at) - at, "dynamic_pressure_pa = 20684.3");
    const fs::path file = dir / "in_pa.toml";
    std::ofstream(file) << text;
    const CaseConfig pa = load_case_config(file.string(), start);
    const OtherRestartHash j = judge_restart_hash(pa, dir.string(), h);
    EXPECT_TRUE(j.accepted) << j.why;
    EXPECT_EQ(j.continued.size(), 2u) << j.why;
  }

  // Another key as well: refused, that key named (and not the dynamic pressure).
  const CaseConfig k4 =
      load_case_config(kCase, with(start, {"case.dynamic_pressure_psi=3.0", "fluid.dissipation_k4=0.0625"}));
  const OtherRestartHash no = judge_restart_hash(k4, dir.string(), h);
  EXPECT_FALSE(no.accepted);
  EXPECT_NE(no.why.find("fluid.dissipation_k4 ("), std::string::npos) << no.why;
  EXPECT_EQ(no.why.substr(0, no.why.find("; also")).find("dynamic_pressure"), std::string::npos) << no.why;

  // A plain restart at another q: refused as before, with the way to do it named.
  const CaseConfig plain = load_case_config(kCase, {"coupler.restart_step=40", "case.dynamic_pressure_psi=3.0"});
  const OtherRestartHash refused = judge_restart_hash(plain, dir.string(), h);
  EXPECT_FALSE(refused.accepted);
  EXPECT_TRUE(refused.continued.empty());
  EXPECT_NE(refused.why.find("case.dynamic_pressure_psi ("), std::string::npos) << refused.why;
  EXPECT_NE(refused.why.find("may change only on a continuation"), std::string::npos) << refused.why;

  // The continued run restarted later from a step of its own: the plain rule.
  const CaseConfig later = load_case_config(
      kCase, {"coupler.restart_step=60", "coupler.continued_from=\"/runs/old\"", "coupler.continued_from_step=40",
              "case.dynamic_pressure_psi=3.0"});
  EXPECT_FALSE(is_continuation_start(later));
  EXPECT_FALSE(judge_restart_hash(later, dir.string(), h).accepted);
  fs::remove_all(dir);
}

TEST(RestartRecord, TheContinuationKeysGoTogether) {
  EXPECT_THROW(load_case_config(kCase, {"coupler.restart_step=40", "coupler.continued_from=\"/runs/old\""}), ConfigError);
  EXPECT_THROW(load_case_config(kCase, {"coupler.restart_step=40", "coupler.continued_from_step=40"}), ConfigError);
  try {
    load_case_config(kCase, {"coupler.restart_step=20", "coupler.continued_from=\"/runs/old\"",
                             "coupler.continued_from_step=40"});
    ADD_FAILURE() << "a restart before the step continued from was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("continued_from_step"), std::string::npos) << e.what();
  }
  // Neither key changes the restart hash: a continuation at the same q has the hash of the run it continues.
  EXPECT_EQ(load_case_config(kCase).restart_hash_hex(),
            load_case_config(kCase, {"coupler.restart_step=40", "coupler.continued_from=\"/runs/old\"",
                                     "coupler.continued_from_step=40"})
                .restart_hash_hex());
}
