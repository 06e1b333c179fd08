// Keys declared once (config/key_table.hpp): the table reads the section with its defaults and
// ranges, gives docs/configuration.md its table (config_doc.hpp; a stale table is found), and
// decides the one restart-hash rule of all three nodes (CaseConfig::restart_hash).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/config/case_config.hpp"
#include "common/config/config_doc.hpp"
#include "common/config/case_section.hpp"
#include "common/config/coupler_section.hpp"
#include "common/config/fluid_section.hpp"
#include "common/config/structure_section.hpp"

using namespace aero::config;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

const KeyDoc& key(const std::vector<KeyDoc>& keys, const std::string& name) {
  for (const auto& k : keys)
    if (k.name == name) return k;
  throw std::runtime_error("no key " + name);
}

std::string write_case(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("aero_cfgdoc_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string p = (dir / "case.toml").string();
  std::ofstream(p) << text;
  return p;
}

const char* const kCase = "[case]\nname = \"t\"\ndynamic_pressure_psi = 2.0\n";

}  // namespace

TEST(KeyTable, DocumentsEveryKeyOfTheSectionOnceWithItsDefault) {
  const auto keys = coupler_keys().docs();
  // Every key a declared section reads is declared, once (the resolved configuration lists what
  // was read); [case] reads one of its two dynamic-pressure keys.
  const CaseConfig cfg = load_case_config(write_case(kCase));
  for (const auto& section : declared_sections()) {
    std::set<std::string> names;
    for (const auto& k : section.keys) EXPECT_TRUE(names.insert(k.name).second) << k.name << " declared twice";
    const auto at = cfg.resolved_toml.find("[" + section.section + "]\n");
    ASSERT_NE(at, std::string::npos) << section.section;
    std::istringstream in(cfg.resolved_toml.substr(at + section.section.size() + 3));
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      if (line[0] == '[') break;  // the next section
      ++lines;
      EXPECT_TRUE(names.count(line.substr(0, line.find(' ')))) << section.section << ": " << line;
    }
    // Not in the resolved configuration when absent from the file: [case] the dynamic-pressure
    // key not given, [structure] damping_ratios and damping_frequencies_hz.
    const std::size_t absent = section.section == "case" ? 1 : section.section == "structure" ? 2
                                                                                              : 0;
    EXPECT_EQ(lines + absent, section.keys.size()) << section.section;
  }
  // Defaults, ranges and units as declared.
  EXPECT_EQ(key(keys, "mode").default_text, "`\"coupled\"`");
  EXPECT_EQ(key(keys, "mode").range_text, "`coupled`, `transport-check`");
  EXPECT_EQ(key(keys, "dt_s").default_text, "0.0001");
  EXPECT_EQ(key(keys, "dt_s").range_text, "> 0");
  EXPECT_EQ(key(keys, "dt_s").unit, "s");
  EXPECT_EQ(key(keys, "relaxation").range_text, "(0, 2]");
  EXPECT_EQ(key(keys, "steps").range_text, "[0, 1e8]");
  EXPECT_EQ(key(keys, "absolute_tolerance_m").default_text, "1e-9");
  EXPECT_EQ(cfg.coupler.dt_s, CouplerSection{}.dt_s);
  // A field of a member ([case] planform) is read and documented like the others.
  const auto case_keys_doc = case_keys().docs();
  EXPECT_EQ(key(case_keys_doc, "root_chord_m").default_text, "0.381");
  EXPECT_EQ(key(case_keys_doc, "root_chord_m").unit, "m");
  EXPECT_EQ(key(case_keys_doc, "mach").range_text, "[0.05, 10)");
  EXPECT_EQ(key(case_keys_doc, "name").default_text, "required");
  EXPECT_EQ(load_case_config(write_case(kCase), {"case.root_chord_m=0.5"}).case_.planform.root_chord_m, 0.5);
  // [fluid]: an integer array, root-chord units; [structure]: defaults converted from imperial.
  const auto fluid_doc = fluid_keys().docs();
  EXPECT_EQ(key(fluid_doc, "grid_points").type, "integer[3]");
  EXPECT_EQ(key(fluid_doc, "grid_points").default_text, "[141, 109, 161]");
  EXPECT_EQ(key(fluid_doc, "grid_points").range_text, "[5, 4000]");
  EXPECT_EQ(key(fluid_doc, "upstream_c").range_text, "(0, 100]");
  EXPECT_EQ(key(fluid_doc, "upstream_c").unit, "root chords");
  EXPECT_EQ(key(fluid_doc, "dissipation_k4").default_text, "0.03125");
  EXPECT_EQ(load_case_config(write_case(kCase), {"fluid.grid_points=[21,17,31]"}).fluid.grid_points[1], 17);
  EXPECT_THROW(load_case_config(write_case(kCase), {"fluid.grid_points=[21,4,31]"}), ConfigError);
  const auto structure_doc = structure_keys().docs();
  EXPECT_EQ(key(structure_doc, "youngs_modulus_pa").default_text, "2.06843e11");  // 30e6 psi
  EXPECT_EQ(key(structure_doc, "thickness_m").default_text, "0.000889");          // 0.035 in
  EXPECT_EQ(key(structure_doc, "poisson_ratio").range_text, "(-1, 0.5)");
  EXPECT_EQ(key(structure_doc, "damping_ratios").type, "number[2]");
  const CaseConfig damped = load_case_config(
      write_case(kCase), {"structure.damping_ratios=[0.01,0.02]", "structure.damping_frequencies_hz=[10.0,50.0]"});
  EXPECT_EQ(damped.structure.damping_frequencies_hz.size(), 2u);
  EXPECT_EQ(damped.structure.damping_frequencies_hz[1], 50.0);
}

TEST(KeyTable, ReadsRangesAsDeclared) {
  EXPECT_THROW(load_case_config(write_case(kCase), {"coupler.relaxation=2.5"}), ConfigError);
  EXPECT_THROW(load_case_config(write_case(kCase), {"coupler.liveliness_lease_s=0.01"}), ConfigError);
  EXPECT_EQ(load_case_config(write_case(kCase), {"coupler.liveliness_lease_s=0.5"}).coupler.liveliness_lease_s, 0.5);
}

TEST(ConfigDoc, TheTableIsRewrittenAndAStaleOneIsNamed) {
  const std::vector<DeclaredSection> sections = declared_sections();
  const std::string doc = slurp(AEROELASTIC_SOURCE_DIR "/docs/configuration.md");
  std::vector<std::string> stale;
  EXPECT_EQ(with_generated_tables(doc, sections, &stale), doc);
  EXPECT_TRUE(stale.empty()) << "run build/bin/config_doc --update docs/configuration.md";
  // A row edited by hand, or a key added without its row: stale, and rewritten.
  std::string edited = doc;
  const auto at = edited.find("| `dt_s` | number | 0.0001 |");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 0, "| `made_up` | number | 1 | | fixed | not a key |\n");
  stale.clear();
  EXPECT_EQ(with_generated_tables(edited, sections, &stale), doc);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0], "coupler");
  // Without the markers the file is refused.
  EXPECT_THROW(with_generated_tables("# no tables\n", sections), ConfigError);
}

using Overrides = std::vector<std::string>;

// The overrides of `changes` (one at a time) that leave the hash `hash_of` of kCase as it is.
template <class HashOf>
Overrides leaving_hash_unchanged(const HashOf& hash_of, const Overrides& changes) {
  const std::string f = write_case(kCase);
  const std::string base = hash_of(load_case_config(f));
  Overrides same;
  for (const auto& s : changes)
    if (hash_of(load_case_config(f, {s})) == base) same.push_back(s);
  return same;
}

TEST(RestartHash, OnlyTheKeysDeclaredMayChangeLeaveIt) {
  const auto restart_hash = [](const CaseConfig& c) { return c.restart_hash_hex(); };
  // May change on a restart: the run's length, outputs and transport timing ...
  const Overrides may_change = {"coupler.steps=99", "coupler.checkpoint_interval=5", "coupler.restart_step=3",
                                "coupler.progress_interval=7", "coupler.history_flush_interval=3",
                                "coupler.node_timeout_s=90.0", "coupler.liveliness_lease_s=5.0",
                                "fluid.vtk_interval=5", "fluid.write_vtk=false", "fluid.steady_start_file=\"s.bin\"",
                                "fluid.forced_periods=5.0", "structure.vtk_interval=2"};
  EXPECT_EQ(leaving_hash_unchanged(restart_hash, may_change), may_change);
  // ... while the handshake still sees every key but restart_step ...
  const Overrides handshake_same = {"coupler.restart_step=3"};
  EXPECT_EQ(leaving_hash_unchanged([](const CaseConfig& c) { return c.hash_hex(); }, may_change), handshake_same);
  // ... and nothing the checkpointed state depends on may change.
  EXPECT_EQ(leaving_hash_unchanged(restart_hash, {"coupler.dt_s=2.0e-4", "coupler.acceleration=\"constant\"",
                                                  "coupler.iterations_log=false", "case.dynamic_pressure_psi=4.0",
                                                  "fluid.phi=0.0", "fluid.threads=2", "structure.thickness_m=1.0e-3"}),
            Overrides{});
  EXPECT_TRUE(may_change_on_restart("coupler", "steps"));
  EXPECT_FALSE(may_change_on_restart("coupler", "dt_s"));
  EXPECT_FALSE(may_change_on_restart("coupler", "no_such_key"));
}

TEST(SteadyFlowHash, OnlyTheKeysDeclaredToDefineTheSteadyFlowEnterIt) {
  const auto steady_hash = [](const CaseConfig& c) { return c.steady_flow_hash_hex(); };
  // The non-dimensional steady flow does not depend on the dimensional free stream, the unsteady
  // scheme, the subiterations, the grid deformation, outputs, the structure or the coupler ...
  const Overrides independent = {
      "case.name=\"other\"", "case.dynamic_pressure_psi=4.0", "case.static_temperature_k=250.0",
      "case.gas_constant=300.0", "fluid.phi=0.0", "fluid.subiterations=5", "fluid.subiteration_method=\"gmres\"",
      "fluid.subiteration_cfl=10.0", "fluid.subiteration_tolerance=1.0e-4", "fluid.dt_subiteration_ratio=2.0",
      "fluid.extrapolate_first_iterate=true", "fluid.update_limit=0.5", "fluid.grid_deformation=\"diffuse\"",
      "fluid.deformation_turn_length_c=0.5", "fluid.threads=2", "fluid.vtk_interval=3",
      "fluid.steady_start_file=\"s.bin\"", "fluid.forced_periods=2.0", "structure.thickness_m=1.0e-3",
      "coupler.dt_s=2.0e-4"};
  EXPECT_EQ(leaving_hash_unchanged(steady_hash, independent), independent);
  // ... but on the geometry, the grid, Mach, alpha, gamma, the spatial scheme and the steady iteration.
  EXPECT_EQ(leaving_hash_unchanged(steady_hash, {"case.mach=0.8", "case.alpha_deg=1.0", "case.gamma=1.3",
                                                 "case.root_chord_m=0.5", "case.surface_points_span=31",
                                                 "fluid.grid_points=[21,17,31]", "fluid.wall_spacing_c=0.02",
                                                 "fluid.dissipation_k4=0.03", "fluid.implicit_dissipation=3.0",
                                                 "fluid.steady_cfl=10.0", "fluid.steady_residual_drop_orders=8.0"}),
            Overrides{});
  EXPECT_TRUE(enters_steady_flow_hash("fluid", "wall_spacing_c"));
  EXPECT_FALSE(enters_steady_flow_hash("fluid", "subiterations_per_exchange"));
  EXPECT_FALSE(enters_steady_flow_hash("structure", "thickness_m"));
  EXPECT_FALSE(enters_steady_flow_hash("fluid", "no_such_key"));
}
