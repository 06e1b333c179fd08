// fluid_node in the "coupled" bus mode (fluid_node/coupled_bus.cpp) as a real process over
// loopback DDS, driven by a scripted coupler in this test (transport::CouplerLink; no
// structure node). Small grid (27 x 19 x 21 nodes, 11 x 9 on the wing), OMP_NUM_THREADS=1.
//
// Reference for the pressures: the same flow computed in this process from the core classes
// (EulerSolver steady start with local time stepping, then DeformingGridFlow with
// dt = [coupler] dt_s U_inf / c_r, paper Eq. 3), and p [Pa] = (Cp_lower - Cp_upper) q_inf. The node and the
// reference run the same arithmetic in the same order on one thread, and DDS carries doubles
// unchanged, so the comparison is bitwise (EXPECT_EQ on doubles), except where the dynamic
// pressure differs (test SteadyStartFileIsReusedAtAnotherDynamicPressure: relative 1e-12, the
// rounding of q_inf = rho U^2 / 2 formed from another rho).
// Domain ids 180..189 (the other DDS tests: 100..139 transport, 150..155 integration, 170..178
// coupler_bus, 190..195 structure, 200..229 the transport benchmark).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <numbers>

#include "tests/integration/process.hpp"
#include "fluid_node/case_setup.hpp"
#include "common/config/case_config.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/forces.hpp"
#include "common/geometry/wing_planform.hpp"
#include "idl/transport/coupling.hpp"
#include "idl/transport/error.hpp"
#include "common/units.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aero;
using namespace aero::transport;
using aero::test::Process;

const char* const kCase = AERO_SOURCE_DIR "/configs/delta_wing_coarse.toml";

std::vector<std::string> small_case(std::vector<std::string> extra = {}) {
  std::vector<std::string> s = {"coupler.mode=\"coupled\"", "case.surface_points_chord=11",
                                "case.surface_points_span=9", "fluid.grid_points=[27,19,21]",
                                "fluid.wall_spacing_c=0.03", "fluid.steady_max_iterations=30",
                                "fluid.subiterations_per_exchange=2", "coupler.dt_s=1.0e-4",
                                "coupler.node_timeout_s=20.0"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

/// The prescribed wing-surface displacement of step n, subiteration p [m]: a bending shape
/// u_z = a (y/b)^2 plus a little chordwise and spanwise motion.
std::vector<double> displacement(const config::CaseConfig& cfg, int n, int p) {
  const auto pts = geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface);
  const double b = cfg.case_.planform.semispan_m, a = 2e-4 * n + 1e-5 * p;
  std::vector<double> d;
  for (const auto& q : pts) {
    const double eta = q.y_m / b;
    d.insert(d.end(), {0.05 * a * eta, 0.02 * a * eta, a * eta * eta});
  }
  return d;
}

/// The same flow in this process (the reference).
class ReferenceFlow {
 public:
  explicit ReferenceFlow(const config::CaseConfig& cfg) : cfg_(cfg) {
    const auto& c = cfg.case_;
    fluid::EulerSolver s(fluid::make_case_grid(cfg), fluid::make_scheme_parameters(cfg),
                         fluid::FreeStream{c.mach, c.alpha_deg * std::numbers::pi / 180.0});
    const fluid::StructuredGrid g0 = s.grid();
    // Steady start: local time stepping until the residual fell steady_residual_drop_orders,
    // reached steady_residual_floor (round-off: at alpha = 0 the flat plate's steady flow is the
    // free stream), or steady_max_iterations were done.
    s.apply_boundary_conditions();
    double r0 = 0.0;
    for (int it = 1; it <= cfg.fluid.steady_max_iterations; ++it) {
      const double r = s.steady_iteration(cfg.fluid.steady_cfl);
      if (it == 1) r0 = r;
      if (r <= cfg.fluid.steady_residual_floor || std::log10(r0 / r) >= cfg.fluid.steady_residual_drop_orders) break;
    }
    s.set_time_levels_from_state();
    const double cr = c.planform.root_chord_m, u = c.velocity_m_s();
    q_pa_ = 0.5 * c.density_kg_m3() * u * u;
    dt_ = cfg.coupler.dt_s * u / cr;
    flow_ = std::make_unique<fluid::DeformingGridFlow>(std::move(s), fluid::AlgebraicGridMotion(g0, *g0.slot, cr), dt_);
  }
  /// One global subiteration p of the current step (p = 1 starts the step).
  std::vector<double> subiterate(int p, const std::vector<double>& d) {
    if (p == 1) flow_->begin_step();
    flow_->move_grid(d);
    auto jump_now = [&] {
      const auto sp = fluid::slot_surface_pressure(flow_->solver());
      std::vector<double> jump(sp.cp_lower.size());
      for (std::size_t k = 0; k < jump.size(); ++k) jump[k] = (sp.cp_lower[k] - sp.cp_upper[k]) * q_pa_;
      return jump;
    };
    // The node's residual: the change of the surface load in the last subiteration relative to
    // the load (fluid::surface_load_change).
    std::vector<double> before = jump_now(), jump = before;
    for (int q = 0; q < cfg_.fluid.subiterations_per_exchange; ++q) {
      flow_->subiteration(dt_ * cfg_.fluid.dt_subiteration_ratio);
      before = jump;
      jump = jump_now();
    }
    residual_ = fluid::surface_load_change(jump, before, q_pa_);
    return jump;
  }
  void commit() { flow_->commit(); }
  [[nodiscard]] double residual() const { return residual_; }

 private:
  const config::CaseConfig& cfg_;
  double q_pa_ = 0.0, dt_ = 0.0, residual_ = 0.0;
  std::unique_ptr<fluid::DeformingGridFlow> flow_;
};

/// A scripted coupler in this process and one fluid_node process.
class FluidRun {
 public:
  FluidRun(int domain, const fs::path& dir, const std::vector<std::string>& sets, const std::string& tag = "")
      : cfg_(config::load_case_config(kCase, sets)), dir_(dir) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    run_id_ = std::string("fb-") + info->name() + tag + "-" + std::to_string(::getpid());
    fs::create_directories(dir_);
    SessionOptions o;
    o.node = kCouplerNode;
    o.run_id = run_id_;
    o.domain = domain;
    o.config_hash = cfg_.hash_hex();
    o.mode = "coupled";
    o.lease_s = cfg_.coupler.liveliness_lease_s;
    session_ = std::make_unique<Session>(o);
    link_ = std::make_unique<CouplerLink>(*session_, std::vector<std::string>{kFluidNode}, cfg_.coupler.node_timeout_s);
    mesh_in_ = &session_->reader<InterfaceMesh>(topics::kFluidMesh, QosKind::latched, {{kFluidNode}});
    to_fluid_ = &session_->writer<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kFluidNode}});
    from_fluid_ = &session_->reader<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kFluidNode}});
    std::vector<std::string> a = {"--config", kCase, "--domain", std::to_string(domain), "--run-id", run_id_,
                                  "--run-dir", dir_.string()};
    for (const auto& s : sets) a.insert(a.end(), {"--set", s});
    log_ = (dir_ / ("fluid_node" + tag + ".log")).string();
    proc_ = std::make_unique<Process>(AERO_FLUID_NODE, a, log_);
    link_->join();
    mesh_ = session_->await(*mesh_in_, {0, 0, kFluidNode}, 20.0, "the fluid interface mesh");
  }
  ~FluidRun() { proc_.reset(); }

  [[nodiscard]] const config::CaseConfig& cfg() const { return cfg_; }
  [[nodiscard]] const InterfaceMesh& mesh() const { return mesh_; }
  [[nodiscard]] std::string log() const { return proc_->log(); }
  int wait() { return proc_->wait(20.0); }

  void init() {
    link_->command(CommandKind::init, "", 0, 0, 0.0, cfg_.coupler.dt_s);
    link_->await_status(kFluidNode, 0, 0, NodeState::ready);
  }
  void restart(int k) {
    link_->command(CommandKind::restart, "", k, 0, k * cfg_.coupler.dt_s, cfg_.coupler.dt_s);
    link_->await_status(kFluidNode, k, 0, NodeState::ready);
  }
  /// SUBITERATE(n, p) with displacement d; returns the published pressure jump [Pa].
  std::vector<double> subiterate(int n, int p, const std::vector<double>& d, Status* status = nullptr) {
    const double t = n * cfg_.coupler.dt_s;
    Displacement m;
    m.header = session_->header(n, p, t);
    m.translation_m = d;
    to_fluid_->write(m);
    link_->command(CommandKind::subiterate, kFluidNode, n, p, t, cfg_.coupler.dt_s);
    const Status st = link_->await_status(kFluidNode, n, p, NodeState::subiterated);
    if (status) *status = st;
    return session_->await(*from_fluid_, {n, p, kFluidNode}, 20.0, "the pressure").pressure_jump_pa;
  }
  void commit(int n) {
    link_->command(CommandKind::commit, "", n, 0, n * cfg_.coupler.dt_s, cfg_.coupler.dt_s);
    link_->await_status(kFluidNode, n, 0, NodeState::committed);
  }
  void checkpoint(int n) {
    link_->command(CommandKind::checkpoint, "", n, 0, n * cfg_.coupler.dt_s, cfg_.coupler.dt_s);
    link_->await_status(kFluidNode, n, 0, NodeState::checkpointed);
  }
  void stop(int n) { link_->stop(n, n * cfg_.coupler.dt_s, "test done"); }

 private:
  config::CaseConfig cfg_;
  fs::path dir_;
  std::string run_id_, log_;
  std::unique_ptr<Session> session_;
  std::unique_ptr<CouplerLink> link_;
  Reader<InterfaceMesh>* mesh_in_ = nullptr;
  Writer<Displacement>* to_fluid_ = nullptr;
  Reader<SurfacePressure>* from_fluid_ = nullptr;
  InterfaceMesh mesh_;
  std::unique_ptr<Process> proc_;
};

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / ("aero_fluid_bus_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// Index of the first differing entry, or -1.
long first_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k] == b[k])) return static_cast<long>(k);
  return -1;
}

int count_lines(const fs::path& p) {
  std::ifstream in(p);
  std::string l;
  int n = 0;
  while (std::getline(in, l)) ++n;
  return n;
}

}  // namespace

TEST(FluidNodeCoupledMode, PressureEqualsTheInProcessDeformingGridFlow) {
  const fs::path dir = test_dir();
  FluidRun run(180, dir, small_case({"fluid.vtk_interval=2"}));
  const auto& cfg = run.cfg();
  // The interface mesh: the wing-surface points, i_chord + n_chord j_span, z = 0.
  const auto pts = geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface);
  ASSERT_EQ(run.mesh().n_points(), pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_EQ(run.mesh().coordinates_m[3 * k], pts[k].x_m);
    EXPECT_EQ(run.mesh().coordinates_m[3 * k + 1], pts[k].y_m);
    EXPECT_EQ(run.mesh().coordinates_m[3 * k + 2], 0.0);
  }
  run.init();
  ReferenceFlow ref(cfg);
  double largest = 0.0;
  for (int n = 1; n <= 3; ++n) {
    for (int p = 1; p <= 2; ++p) {
      const auto d = displacement(cfg, n, p);
      Status st;
      const auto got = run.subiterate(n, p, d, &st);
      const auto want = ref.subiterate(p, d);
      ASSERT_EQ(got.size(), pts.size());
      const long k = first_difference(got, want);
      EXPECT_EQ(k, -1) << "step " << n << " p " << p << ": point " << k << " got " << got[std::max(k, 0L)] << " Pa, want "
                       << want[std::max(k, 0L)] << " Pa";
      EXPECT_EQ(st.residual, ref.residual());
      EXPECT_EQ(st.iterations, 2);
      for (double v : got) largest = std::max(largest, std::abs(v));
    }
    run.commit(n);
    ref.commit();
  }
  EXPECT_GT(largest, 1.0) << "the pressure jump should not be trivially zero";
  run.stop(3);
  EXPECT_EQ(run.wait(), 0) << run.log();
  EXPECT_TRUE(fs::exists(dir / "steady_flow.bin"));
  EXPECT_EQ(count_lines(dir / "fluid_history.csv"), 4);  // header + 3 steps
  EXPECT_TRUE(fs::exists(dir / "flow_step_000002.vts"));
  EXPECT_FALSE(fs::exists(dir / "flow_step_000001.vts"));
  std::printf("coupled fluid_node over DDS: 3 steps x 2 subiterations bitwise equal to the in-process flow, |dp| up to %.4g Pa\n",
              largest);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(FluidNodeCoupledMode, RepeatedSubiterationGivesIdenticalPressure) {
  const fs::path dir = test_dir();
  FluidRun run(181, dir, small_case());
  const auto& cfg = run.cfg();
  run.init();
  const auto d1 = displacement(cfg, 1, 1), d2 = displacement(cfg, 1, 2);
  const auto a1 = run.subiterate(1, 1, d1);
  const auto a2 = run.subiterate(1, 2, d2);
  const auto b2 = run.subiterate(1, 2, d2);  // p = 2 again: from the iterate after p = 1
  const auto c1 = run.subiterate(1, 1, d1);  // the step again from the committed state
  const auto c2 = run.subiterate(1, 2, d2);
  EXPECT_EQ(first_difference(a2, b2), -1);
  EXPECT_EQ(first_difference(a1, c1), -1);
  EXPECT_EQ(first_difference(a2, c2), -1);
  EXPECT_NE(first_difference(a1, a2), -1) << "p = 2 should differ from p = 1";
  run.commit(1);
  run.stop(1);
  EXPECT_EQ(run.wait(), 0) << run.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(FluidNodeCoupledMode, CheckpointRestartContinuesIdentically) {
  const fs::path dir = test_dir();
  std::vector<std::vector<double>> first;
  {
    FluidRun run(182, dir, small_case());
    run.init();
    for (int n = 1; n <= 4; ++n) {
      for (int p = 1; p <= 2; ++p) {
        auto got = run.subiterate(n, p, displacement(run.cfg(), n, p));
        if (n > 2) first.push_back(std::move(got));
      }
      run.commit(n);
      if (n == 2) run.checkpoint(2);
    }
    run.stop(4);
    ASSERT_EQ(run.wait(), 0) << run.log();
  }
  ASSERT_TRUE(fs::exists(dir / "checkpoints" / "fluid_node_step_000002.bin"));
  {
    FluidRun run(182, dir, small_case(), "-restart");
    run.restart(2);
    std::size_t r = 0;
    for (int n = 3; n <= 4; ++n) {
      for (int p = 1; p <= 2; ++p)
        EXPECT_EQ(first_difference(run.subiterate(n, p, displacement(run.cfg(), n, p)), first[r++]), -1)
            << "step " << n << " p " << p;
      run.commit(n);
    }
    run.stop(4);
    EXPECT_EQ(run.wait(), 0) << run.log();
  }
  EXPECT_EQ(count_lines(dir / "fluid_history.csv"), 5);  // header + steps 1..4 (1, 2 kept from the first run)
  // Another case (here a different dissipation coefficient) refuses the checkpoint, naming it.
  {
    FluidRun run(182, dir, small_case({"fluid.dissipation_k4=0.03"}), "-other");
    try {
      run.restart(2);
      ADD_FAILURE() << "a checkpoint of another case was accepted";
    } catch (const TransportError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("fluid_node"), std::string::npos) << m;
      EXPECT_NE(m.find("fluid_node_step_000002.bin"), std::string::npos) << m;
      EXPECT_NE(m.find("hash"), std::string::npos) << m;
    }
    EXPECT_NE(run.wait(), 0);
  }
  // A missing checkpoint: FAILED naming the path.
  {
    FluidRun run(182, dir, small_case(), "-missing");
    try {
      run.restart(7);
      ADD_FAILURE() << "a missing checkpoint was accepted";
    } catch (const TransportError& e) {
      EXPECT_NE(std::string(e.what()).find("fluid_node_step_000007.bin"), std::string::npos) << e.what();
    }
    EXPECT_NE(run.wait(), 0);
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

namespace {

/// Runs INIT and SUBITERATE(1, 1) with `d`; expects FAILED with all of `words` and a non-zero exit.
void expect_failure(int domain, const std::string& tag, const std::vector<double>& d, const std::vector<std::string>& words) {
  const fs::path dir = test_dir() / tag;
  FluidRun run(domain, dir, small_case(), tag);
  run.init();
  try {
    run.subiterate(1, 1, d);
    ADD_FAILURE() << tag << ": no failure reported";
  } catch (const TransportError& e) {
    const std::string m = e.what();
    for (const auto& w : words) EXPECT_NE(m.find(w), std::string::npos) << tag << ": '" << w << "' not in: " << m;
    std::printf("%s: %s\n", tag.c_str(), m.c_str());
  }
  EXPECT_NE(run.wait(), 0) << run.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir.parent_path());
}

}  // namespace

TEST(FluidNodeCoupledMode, NanDisplacementFailsNamingNodeAndPoint) {
  const auto cfg = config::load_case_config(kCase, small_case());
  auto d = displacement(cfg, 1, 1);
  d[3 * 40 + 2] = std::numeric_limits<double>::quiet_NaN();
  expect_failure(183, "nan", d, {"fluid_node", "step 1 subiteration 1", "non-finite displacement", "wing-surface point 40"});
}

TEST(FluidNodeCoupledMode, FoldingDisplacementFailsNamingNodeAndStep) {
  const auto cfg = config::load_case_config(kCase, small_case());
  auto d = displacement(cfg, 1, 1);
  d[3 * 40] = 0.2;  // one interior wing point 0.2 m downstream: past its chordwise neighbours
  expect_failure(184, "fold", d, {"fluid_node", "step 1 subiteration 1", "folds the fluid grid"});
}

TEST(FluidNodeCoupledMode, SteadyStartFileGivesTheSameFirstStep) {
  const fs::path dir = test_dir();
  std::vector<double> computed;
  const auto d = displacement(config::load_case_config(kCase, small_case()), 1, 1);
  {
    FluidRun run(185, dir / "a", small_case());
    run.init();
    computed = run.subiterate(1, 1, d);
    run.commit(1);
    run.stop(1);
    ASSERT_EQ(run.wait(), 0) << run.log();
  }
  const std::string file = "fluid.steady_start_file=\"" + (dir / "a" / "steady_flow.bin").string() + "\"";
  {
    FluidRun run(185, dir / "b", small_case({file}));
    run.init();
    EXPECT_EQ(first_difference(run.subiterate(1, 1, d), computed), -1);
    run.stop(0);
    EXPECT_EQ(run.wait(), 0) << run.log();
    EXPECT_NE(run.log().find("steady flow read from"), std::string::npos) << run.log();
  }
  // The non-dimensional steady flow depends on Mach and alpha only: the same file serves another
  // dynamic pressure, and the pressures scale with q_inf.
  {
    FluidRun run(185, dir / "c", small_case({file, "case.dynamic_pressure_psi=4.0"}));
    run.init();
    const auto got = run.subiterate(1, 1, d);
    run.stop(0);
    EXPECT_EQ(run.wait(), 0) << run.log();
    // Same Mach and temperature, so the same U_inf and non-dimensional dt and displacement: the
    // same non-dimensional flow; p = (Cp_l - Cp_u) q_inf scales with q_inf. Tolerance: the
    // rounding of q_inf = rho U^2 / 2 from the other rho and of the scaling (a few ulps).
    const config::CaseConfig base = config::load_case_config(kCase, small_case());
    const double ratio =
        fluid::flow_scales(run.cfg()).dynamic_pressure_pa() / fluid::flow_scales(base).dynamic_pressure_pa();
    EXPECT_NEAR(ratio, 4.0 * units::pa_per_psi / base.case_.dynamic_pressure_pa, 1e-12);
    ASSERT_EQ(got.size(), computed.size());
    double err = 0.0, big = 0.0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      err = std::max(err, std::abs(got[k] - ratio * computed[k]));
      big = std::max(big, std::abs(ratio * computed[k]));
    }
    EXPECT_GT(big, 1.0);
    EXPECT_LE(err, 1e-12 * big) << "max |p - p_ref q'/q| = " << err << " Pa of " << big << " Pa";
  }
  // Another Mach number: refused, naming the key and the file.
  {
    FluidRun run(185, dir / "d", small_case({file, "case.mach=0.8"}));
    try {
      run.init();
      ADD_FAILURE() << "a steady flow of another Mach number was accepted";
    } catch (const TransportError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("steady_start_file"), std::string::npos) << m;
      EXPECT_NE(m.find("steady_flow.bin"), std::string::npos) << m;
      EXPECT_NE(m.find("M = 0.87"), std::string::npos) << m;
    }
    EXPECT_NE(run.wait(), 0);
  }
  // Another grid: refused, naming the file and both sizes.
  {
    FluidRun run(185, dir / "e", small_case({file, "fluid.grid_points=[27,19,23]"}));
    try {
      run.init();
      ADD_FAILURE() << "a steady flow of another grid was accepted";
    } catch (const TransportError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("steady_start_file"), std::string::npos) << m;
      EXPECT_NE(m.find("27 x 19 x 21"), std::string::npos) << m;
    }
    EXPECT_NE(run.wait(), 0);
  }
  // An edited density (one byte of the file's state): refused by the checksum, naming the file,
  // before anything is written.
  {
    const fs::path edited = dir / "edited_steady_flow.bin";
    {
      std::ifstream in(dir / "a" / "steady_flow.bin", std::ios::binary);
      std::string b((std::istreambuf_iterator<char>(in)), {});
      b[b.size() / 3] = static_cast<char>(b[b.size() / 3] ^ 0x04);
      std::ofstream(edited, std::ios::binary | std::ios::trunc) << b;
    }
    FluidRun run(185, dir / "f", small_case({"fluid.steady_start_file=\"" + edited.string() + "\""}));
    try {
      run.init();
      ADD_FAILURE() << "an edited steady flow was accepted";
    } catch (const TransportError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(edited.string() + ": checksum mismatch"), std::string::npos) << m;
      EXPECT_NE(m.find("leave [fluid] steady_start_file empty"), std::string::npos) << m;
    }
    EXPECT_NE(run.wait(), 0);
    EXPECT_FALSE(fs::exists(dir / "f" / "fluid_history.csv"));
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(FluidNodeCoupledMode, HashesSayWhichSettingsDefineTheFlow) {
  const auto base = config::load_case_config(kCase, small_case());
  auto with = [](const std::string& s) { return config::load_case_config(kCase, small_case({s})); };
  // The non-dimensional steady flow: not the dynamic pressure, temperature or time step ...
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("case.dynamic_pressure_psi=4.0")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("case.static_temperature_k=250.0")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("coupler.dt_s=2.0e-4")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("structure.thickness_m=1.0e-3")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.subiteration_method=\"gmres\"")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.subiteration_cfl=10.0")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.subiteration_tolerance=1.0e-4")));
  EXPECT_EQ(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.grid_deformation=\"diffuse\"")));
  // ... but Mach, alpha, the grid and the dissipation.
  EXPECT_NE(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("case.mach=0.8")));
  EXPECT_NE(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("case.alpha_deg=1.0")));
  EXPECT_NE(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.wall_spacing_c=0.02")));
  EXPECT_NE(fluid::steady_flow_hash(base), fluid::steady_flow_hash(with("fluid.dissipation_k4=0.03")));
  // Restart (the one rule of all three nodes, CaseConfig::restart_hash): a continuation may change
  // the number of steps and outputs, nothing else.
  EXPECT_EQ(base.restart_hash_hex(), with("coupler.steps=99").restart_hash_hex());
  EXPECT_EQ(base.restart_hash_hex(), with("fluid.vtk_interval=5").restart_hash_hex());
  EXPECT_NE(base.restart_hash_hex(), with("case.dynamic_pressure_psi=4.0").restart_hash_hex());
  EXPECT_NE(base.restart_hash_hex(), with("coupler.dt_s=2.0e-4").restart_hash_hex());
}

TEST(FluidNodeCoupledMode, BlownUpFlowFailsNamingTheGridNodeAndPosition) {
  // The whole wing jumping between z = +-3 cm every step of 1e-4 s (600 m/s, twice U_inf) with a
  // huge subiteration step (dtau = 100 dt): the flow loses positivity or finiteness within a few
  // steps, and the node names the grid node and its position in metres.
  const auto cfg = config::load_case_config(kCase, small_case());
  const auto pts = geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface);
  const fs::path dir = test_dir();
  FluidRun run(186, dir, small_case({"fluid.dt_subiteration_ratio=100.0"}));
  run.init();
  std::string m;
  int n = 1;
  try {
    for (; n <= 10; ++n) {
      std::vector<double> d(3 * pts.size(), 0.0);
      for (std::size_t k = 0; k < pts.size(); ++k) d[3 * k + 2] = n % 2 ? 0.03 : -0.03;
      run.subiterate(n, 1, d);
      run.commit(n);
    }
  } catch (const TransportError& e) {
    m = e.what();
  }
  ASSERT_FALSE(m.empty()) << "no failure in 10 steps";
  for (const std::string& w : {std::string("fluid_node"), "step " + std::to_string(n) + " subiteration 1",
                               std::string("at grid node (i, j, k) = ("), std::string(") m")})
    EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
  std::printf("blown-up flow: %s\n", m.c_str());
  EXPECT_NE(run.wait(), 0) << run.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

namespace {

/// The pressures and the load changes (the residual the coupler tests) of 4 steps x 2
/// subiterations of the prescribed motion, with `threads` OpenMP threads ([fluid] threads).
struct ThreadRun {
  std::vector<std::vector<double>> pressures;
  std::vector<double> load_changes;
};

ThreadRun run_with_threads(int domain, const std::vector<std::string>& sets, int threads) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("aero_fluid_bus_" + std::string(info->name()) + "_" +
                                                    std::to_string(domain) + "_t" + std::to_string(threads) + "_" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<std::string> s = sets;
  s.push_back("fluid.threads=" + std::to_string(threads));
  FluidRun run(domain, dir, small_case(s), "-t" + std::to_string(threads));
  run.init();
  ThreadRun r;
  for (int n = 1; n <= 4; ++n) {
    for (int p = 1; p <= 2; ++p) {
      Status st;
      r.pressures.push_back(run.subiterate(n, p, displacement(run.cfg(), n, p), &st));
      r.load_changes.push_back(st.residual);
    }
    run.commit(n);
  }
  run.stop(4);
  EXPECT_EQ(run.wait(), 0) << run.log();
  EXPECT_NE(run.log().find(std::to_string(threads) + " threads"), std::string::npos) << run.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  return r;
}

}  // namespace

/// Largest |a - b| over the largest |a| of all the pressures; counts the differing values.
double thread_difference(const ThreadRun& one, const ThreadRun& two, long* differing) {
  double diff = 0.0, scale = 0.0;
  *differing = 0;
  for (std::size_t k = 0; k < one.pressures.size(); ++k)
    for (std::size_t q = 0; q < one.pressures[k].size(); ++q) {
      const double a = one.pressures[k][q], b = two.pressures[k][q];
      if (!(a == b)) ++*differing;
      diff = std::max(diff, std::abs(a - b));
      scale = std::max(scale, std::abs(a));
    }
  return diff / scale;
}

// [fluid] threads enters the restart hash (a restart keeps the thread count) because of this
// pair of tests. The reference of each: the same case on one thread; 4 steps x 2 subiterations.
// The factored subiterations (EulerSolver: pointwise residual, line sweeps) and the grid motion
// compute each value of the state from its own node or line, whatever the thread count (their
// OpenMP reductions are norms that are only reported or tested against a bound), so 2 threads
// give the pressures and load changes of 1 to the bit, with the grid translated or diffused ...
TEST(FluidNodeCoupledMode, ThreadCountLeavesTheFactoredSubiterationsBitwiseTheSame) {
  int domain = 187;
  for (const auto& sets : {std::vector<std::string>{}, std::vector<std::string>{"fluid.grid_deformation=\"diffuse\""}}) {
    const ThreadRun one = run_with_threads(domain, sets, 1), two = run_with_threads(domain, sets, 2);
    ++domain;
    long differing = 0;
    const double rel = thread_difference(one, two, &differing);
    EXPECT_EQ(differing, 0) << (sets.empty() ? "translate" : sets[0]) << ": largest relative difference " << rel;
    for (std::size_t k = 0; k < one.load_changes.size(); ++k) EXPECT_EQ(one.load_changes[k], two.load_changes[k]);
  }
}

// ... while the GMRES subiterations (NewtonKrylov) form their dot products per thread and add
// the partial sums in thread order: another thread count changes the last digits (measured:
// 791 of 792 pressures, up to 1.1e-10 of the largest |p| after 4 steps). Should this test fail on
// "no difference", the thread count no longer changes any result and [fluid] threads can be
// declared Restart::may_change (common/config/fluid_section.cpp).
TEST(FluidNodeCoupledMode, ThreadCountChangesTheGmresSubiterationsInTheLastDigits) {
  const std::vector<std::string> sets = {"fluid.subiteration_method=\"gmres\""};
  const ThreadRun one = run_with_threads(189, sets, 1), two = run_with_threads(189, sets, 2);
  long differing = 0;
  const double rel = thread_difference(one, two, &differing);
  std::printf("gmres subiterations, 2 threads against 1: %ld of %zu pressures differ, up to %.2e of the largest |p|\n",
              differing, one.pressures.size() * one.pressures[0].size(), rel);
  EXPECT_GT(differing, 0) << "gmres on 2 threads gives the bits of 1 thread: see the comment above";
  EXPECT_LT(rel, 1e-6) << "more than round-off grown over 4 steps";
}
