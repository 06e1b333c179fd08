// structure_node in the "coupled" bus mode (structure_node/coupled_bus.cpp) as a real process
// over loopback DDS, driven by a scripted coupler in this test (CouplerLink of idl/transport with
// the structure node only), on the coarse delta wing (configs/delta_wing_coarse.toml, 357 nodes).
//
// Reference: the same StructuralStepper (structure_node/core) run in this process on the model
// built from the same case file by the same functions (structure_node/model_setup.hpp,
// initial_condition.hpp) under the same loads. The node's answers must be BITWISE equal: both
// sides run the same compiled code (the structure_core / structure_setup libraries) on the same
// inputs (the pressure doubles and the displacement doubles cross DDS unchanged: CDR carries IEEE
// doubles as they are) in the same order of solver calls from a fresh stepper, single-threaded,
// so there is nothing that could differ; a difference would be a bug (state leaking between
// subiterations, a lossy conversion, a different model). Domains 190..195: used by no other test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include "tests/integration/process.hpp"
#include "structure_node/initial_condition.hpp"
#include "structure_node/model_setup.hpp"
#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/node_checkpoint.hpp"
#include "structure_node/core/structural_stepper.hpp"
#include "idl/transport/coupling.hpp"

using aero::test::Process;
using namespace aero;
using namespace aero::transport;
namespace fs = std::filesystem;

namespace {

const char* const kCase = AEROELASTIC_SOURCE_DIR "/configs/delta_wing_coarse.toml";
constexpr double kDt = 1.0e-3;  // [s]

std::vector<std::string> case_sets(std::vector<std::string> extra = {}) {
  std::vector<std::string> s = {"coupler.mode=\"coupled\"", "coupler.dt_s=1.0e-3", "coupler.node_timeout_s=20.0",
                                "coupler.liveliness_lease_s=2.0"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

/// A per-test folder (kept when the test fails).
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / (std::string("aero_sbus_") + info->name() + "_" + std::to_string(::getpid()));
  return d;
}

struct Answer {
  std::vector<double> translation, rotation;
  Status status;
};

/// structure_node as a process, and this test as its coupler.
class ScriptedCoupler {
 public:
  ScriptedCoupler(int domain, const fs::path& dir, const std::vector<std::string>& sets, const std::string& tag)
      : cfg_(config::load_case_config(kCase, sets)) {
    run_id_ = "sbus-" + tag + "-" + std::to_string(::getpid());
    std::vector<std::string> args = {"--config", kCase, "--domain", std::to_string(domain), "--run-id", run_id_,
                                     "--run-dir", dir.string()};
    for (const auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    log_ = (dir / ("structure_node_" + tag + ".log")).string();
    node_ = std::make_unique<Process>(STRUCTURE_NODE_EXE, args, log_);
    SessionOptions o;
    o.node = kCouplerNode;
    o.run_id = run_id_;
    o.domain = domain;
    o.config_hash = cfg_.hash_hex();
    o.mode = "coupled";
    o.lease_s = cfg_.coupler.liveliness_lease_s;
    session_ = std::make_unique<Session>(o);
    link_ = std::make_unique<CouplerLink>(*session_, std::vector<std::string>{kStructureNode}, 20.0);
    mesh_in_ = &session_->reader<InterfaceMesh>(topics::kStructureMesh, QosKind::latched, {{kStructureNode}});
    loads_out_ = &session_->writer<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kStructureNode}});
    disp_in_ = &session_->reader<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kStructureNode}});
    link_->join();
    mesh = session_->await(*mesh_in_, {0, 0, kStructureNode}, 20.0, "the structure mesh");
  }
  ~ScriptedCoupler() {
    link_.reset();
    session_.reset();
    node_.reset();  // kills the node if still running
  }

  void init() {
    link_->command(CommandKind::init, "", 0, 0, 0.0, kDt);
    link_->await_status(kStructureNode, 0, 0, NodeState::ready);
  }
  void restart(int step) {
    link_->command(CommandKind::restart, "", step, 0, step * kDt, kDt);
    link_->await_status(kStructureNode, step, 0, NodeState::ready);
  }
  Answer subiterate(int step, int sub, const std::vector<double>& p) {
    StructuralLoads l;
    l.pressure_jump_pa = p;
    l.header = session_->header(step, sub, step * kDt);
    loads_out_->write(l);
    link_->command(CommandKind::subiterate, kStructureNode, step, sub, step * kDt, kDt);
    // The status first: a FAILED one ends the wait with the node's message (the node writes the
    // Displacement before its SUBITERATED status, so the displacement is there after it).
    const Status st = link_->await_status(kStructureNode, step, sub, NodeState::subiterated);
    const Displacement d = session_->await(*disp_in_, {step, sub, kStructureNode}, 20.0, "the displacement");
    return Answer{d.translation_m, d.rotation_rad, st};
  }
  void commit(int step) {
    link_->command(CommandKind::commit, "", step, 0, step * kDt, kDt);
    link_->await_status(kStructureNode, step, 0, NodeState::committed);
  }
  void checkpoint(int step) {
    link_->command(CommandKind::checkpoint, "", step, 0, step * kDt, kDt);
    link_->await_status(kStructureNode, step, 0, NodeState::checkpointed);
  }
  void stop(int step) { link_->stop(step, step * kDt, "test done"); }
  /// The node's exit code (waits).
  int wait() { return node_->wait(20.0); }
  [[nodiscard]] std::string log() const { return node_->log(); }
  [[nodiscard]] const config::CaseConfig& cfg() const { return cfg_; }
  [[nodiscard]] std::size_t n() const { return mesh.n_points(); }

  InterfaceMesh mesh;

 private:
  config::CaseConfig cfg_;
  std::string run_id_, log_;
  std::unique_ptr<Process> node_;
  std::unique_ptr<Session> session_;
  std::unique_ptr<CouplerLink> link_;
  Reader<InterfaceMesh>* mesh_in_ = nullptr;
  Writer<StructuralLoads>* loads_out_ = nullptr;
  Reader<Displacement>* disp_in_ = nullptr;
};

/// The in-process reference: the node's model and stepper built from the same case file.
struct Reference {
  explicit Reference(const config::CaseConfig& cfg, const fs::path& dir)
      : base(structure::build_model(cfg, (fs::create_directories(dir), dir.string()))),
        model(base, structure::model_kind_from_name(cfg.structure.model)),
        M(base.make_matrix()) {
    base.assemble_mass(M);
    ic = structure::initial_condition(cfg.structure, base, M);
    const structure::RayleighDamping d = structure::rayleigh(cfg.structure);
    stepper = std::make_unique<structure::StructuralStepper>(model, M, d.alpha_per_s, d.beta_s,
                                                             structure::newton_options(cfg.structure), ic.velocity());
  }
  Answer subiterate(const std::vector<double>& p) {
    const Eigen::VectorXd pv = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
    const structure::StepStatus s = stepper->subiterate(kDt, pv);
    Eigen::VectorXd t, r;
    stepper->nodal_motion(t, r);
    Answer a{{t.data(), t.data() + t.size()}, {r.data(), r.data() + r.size()}, {}};
    a.status.residual = s.residual_n;
    a.status.iterations = s.newton_iterations;
    return a;
  }
  structure::LinearShellModel base;
  structure::NonlinearShellModel model;
  structure::SparseMatrix M;
  structure::InitialCondition ic;
  std::unique_ptr<structure::StructuralStepper> stepper;
};

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

void expect_same(const Answer& node, const Answer& ref, const std::string& what) {
  EXPECT_EQ(node.translation, ref.translation) << what << ": max |diff| " << max_abs_diff(node.translation, ref.translation);
  EXPECT_EQ(node.rotation, ref.rotation) << what << ": max |diff| " << max_abs_diff(node.rotation, ref.rotation);
  EXPECT_EQ(node.status.iterations, ref.status.iterations) << what;
  EXPECT_EQ(node.status.residual, ref.status.residual) << what;
}

double max_uz(const Answer& a) {
  double m = 0.0;
  for (std::size_t i = 2; i < a.translation.size(); i += 3) m = std::max(m, std::abs(a.translation[i]));
  return m;
}

std::vector<double> uniform(std::size_t n, double p) { return std::vector<double>(n, p); }

/// The coupler-side error (the node's FAILED message) of `f`, or "" when it did not fail.
template <class F>
std::string failure_of(F f) {
  try {
    f();
  } catch (const TransportError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the node did not report a failure";
  return "";
}

}  // namespace

// (a) INIT + steps of SUBITERATE(uniform pressure)/COMMIT equal the in-process stepper;
// (b) repeated subiterations of a step with the same loads are identical;
// (c) CHECKPOINT at step 3, a fresh process with RESTART 3 continues identically.
// Full Newton from the committed state (modified Newton and warm starts off): the answer of a
// subiteration depends on its loads alone, so (b) and (c) hold bitwise for any order of loads.
TEST(StructureNodeCoupledBus, MatchesInProcessStepperRepeatsExactlyAndRestartsFromCheckpoint) {
  const fs::path dir = test_dir();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto sets = case_sets({"structure.vtk_interval=2", "structure.newton_reuse_factorization=false",
                               "structure.subiteration_warm_start=false"});
  std::vector<Answer> tail;  // steps 4 and 5 of the first run
  {
    ScriptedCoupler c(190, dir, sets, "first");
    const std::size_t n = c.n();
    ASSERT_EQ(n, 357u);
    Reference ref(c.cfg(), dir / "ref");
    c.init();
    for (int step = 1; step <= 3; ++step) {
      // Two subiterations of each step with different loads, the second one committed.
      const auto p1 = uniform(n, 100.0 * step), p2 = uniform(n, 100.0 * step + 50.0);
      expect_same(c.subiterate(step, 1, p1), ref.subiterate(p1), "step " + std::to_string(step) + " sub 1");
      const Answer a = c.subiterate(step, 2, p2);
      expect_same(a, ref.subiterate(p2), "step " + std::to_string(step) + " sub 2");
      EXPECT_GT(a.status.iterations, 0);
      EXPECT_GT(max_uz(a), 0.0);
      std::printf("step %d, p = %g Pa: %d Newton iterations, |r| = %.3g N, max u_z = %.6g m\n", step, p2[0],
                  a.status.iterations, a.status.residual, max_uz(a));
      c.commit(step);
      ref.stepper->commit();
    }
    c.checkpoint(3);
    EXPECT_TRUE(fs::exists(dir / "checkpoints" / "structure_node_step_000003.bin"));
    // (b) step 4: the same loads twice, other loads, the same loads again: identical answers.
    const auto pa = uniform(n, 420.0), pb = uniform(n, 800.0);
    const Answer s1 = c.subiterate(4, 1, pa), s2 = c.subiterate(4, 2, pa), s3 = c.subiterate(4, 3, pb),
                 s4 = c.subiterate(4, 4, pa);
    EXPECT_EQ(s1.translation, s2.translation);
    EXPECT_EQ(s1.rotation, s2.rotation);
    EXPECT_EQ(s1.translation, s4.translation) << "max |diff| " << max_abs_diff(s1.translation, s4.translation);
    EXPECT_EQ(s1.rotation, s4.rotation);
    EXPECT_NE(s1.translation, s3.translation);
    c.commit(4);
    tail.push_back(s4);
    tail.push_back(c.subiterate(5, 1, uniform(n, 500.0)));
    c.commit(5);
    c.stop(5);
    EXPECT_EQ(c.wait(), 0) << c.log();
    EXPECT_NE(c.log().find("committed through step 5; this process: 11 subiterations"), std::string::npos) << c.log();
    // vtk_interval = 2: the deformed wing after steps 2 and 4 only.
    EXPECT_TRUE(fs::exists(dir / "structure_step_000002.vtu"));
    EXPECT_TRUE(fs::exists(dir / "structure_step_000004.vtu"));
    EXPECT_FALSE(fs::exists(dir / "structure_step_000003.vtu"));
  }
  {
    ScriptedCoupler c(191, dir, sets, "restart");
    const std::size_t n = c.n();
    c.restart(3);
    const Answer r4 = c.subiterate(4, 1, uniform(n, 420.0));
    c.commit(4);
    const Answer r5 = c.subiterate(5, 1, uniform(n, 500.0));
    c.commit(5);
    EXPECT_EQ(r4.translation, tail[0].translation) << "max |diff| " << max_abs_diff(r4.translation, tail[0].translation);
    EXPECT_EQ(r5.translation, tail[1].translation) << "max |diff| " << max_abs_diff(r5.translation, tail[1].translation);
    EXPECT_EQ(r5.rotation, tail[1].rotation);
    c.stop(5);
    EXPECT_EQ(c.wait(), 0) << c.log();
    EXPECT_NE(c.log().find("restarted from"), std::string::npos) << c.log();
  }
  {
    // Another case configuration (hash) must not restart from that checkpoint.
    ScriptedCoupler c(192, dir, case_sets({"structure.rayleigh_alpha_per_s=1.0"}), "other_hash");
    const std::string msg = failure_of([&] { c.restart(3); });
    EXPECT_NE(msg.find("structure_node_step_000003.bin: written with case configuration hash"), std::string::npos)
        << msg;
    EXPECT_NE(c.wait(), 0) << c.log();
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// The defaults (modified Newton with factorization reuse, warm-started subiterations): the node
// equals the in-process stepper given the same sequence of loads, and a process restarted from
// a checkpoint continues exactly as the uninterrupted one when it gets the same loads (what the
// coupler's restart sends).
TEST(StructureNodeCoupledBus, ModifiedNewtonMatchesInProcessStepperAndRestartsExactly) {
  const fs::path dir = test_dir();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto sets = case_sets();
  const auto loads = [](int step, int sub) { return 300.0 * step + 10.0 * sub; };
  std::vector<Answer> tail;  // steps 4 and 5 of the first run
  {
    ScriptedCoupler c(196, dir, sets, "first");
    const std::size_t n = c.n();
    Reference ref(c.cfg(), dir / "ref");
    c.init();
    for (int step = 1; step <= 5; ++step) {
      Answer last;
      for (int sub = 1; sub <= 3; ++sub) {
        const auto p = uniform(n, loads(step, sub));
        last = c.subiterate(step, sub, p);
        if (step <= 3) expect_same(last, ref.subiterate(p), "step " + std::to_string(step) + " sub " + std::to_string(sub));
      }
      c.commit(step);
      if (step <= 3) ref.stepper->commit();
      if (step == 3) c.checkpoint(3);
      if (step >= 4) tail.push_back(last);
    }
    c.stop(5);
    EXPECT_EQ(c.wait(), 0) << c.log();
  }
  {
    ScriptedCoupler c(197, dir, sets, "restart");
    const std::size_t n = c.n();
    c.restart(3);
    for (int step = 4; step <= 5; ++step) {
      Answer last;
      for (int sub = 1; sub <= 3; ++sub) last = c.subiterate(step, sub, uniform(n, loads(step, sub)));
      c.commit(step);
      EXPECT_EQ(last.translation, tail[static_cast<std::size_t>(step - 4)].translation)
          << "step " << step << ": max |diff| " << max_abs_diff(last.translation, tail[static_cast<std::size_t>(step - 4)].translation);
      EXPECT_EQ(last.rotation, tail[static_cast<std::size_t>(step - 4)].rotation);
    }
    c.stop(5);
    EXPECT_EQ(c.wait(), 0) << c.log();
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// (d) Newton failure and a NaN pressure: FAILED naming the node, the step and the subiteration,
// and a non-zero exit.
TEST(StructureNodeCoupledBus, NewtonFailureAndNanPressureFailTheNodeWithContext) {
  const fs::path dir = test_dir();
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    // 1e5 Pa (14.5 psi) in one step of 1 ms, with a single Newton iteration allowed: the step's
    // co-rotational response (mm) leaves a residual far above the 1e-8 relative tolerance.
    ScriptedCoupler c(193, dir, case_sets({"structure.newton_max_iterations=1"}), "newton");
    c.init();
    const std::string msg = failure_of([&] { c.subiterate(1, 1, uniform(c.n(), 1.0e5)); });
    EXPECT_NE(msg.find("structure_node failed at step 1 subiteration 1: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("Newton failed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("|r| = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("smaller [coupler] dt_s"), std::string::npos) << msg;
    EXPECT_NE(c.wait(), 0) << c.log();
  }
  {
    ScriptedCoupler c(194, dir, case_sets(), "nan");
    c.init();
    auto p = uniform(c.n(), 100.0);
    c.subiterate(1, 1, p);
    p[17] = std::nan("");
    const std::string msg = failure_of([&] { c.subiterate(1, 2, p); });
    EXPECT_NE(msg.find("structure_node failed at step 1 subiteration 2: the pressure jump from the coupler is not finite"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("at structure node 17 ("), std::string::npos) << msg;
    EXPECT_NE(c.wait(), 0) << c.log();
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// (e) first_bending_mode: the initial velocity is mode 1 of the linear model with the requested
// largest transverse velocity; the node's first step from it equals the in-process stepper's, and
// with no load its largest u_z is the modal SDOF's exact first Newmark step.
TEST(StructureNodeCoupledBus, FirstBendingModeInitialVelocity) {
  const fs::path dir = test_dir();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double v_max = 0.2;  // [m/s]
  ScriptedCoupler c(195, dir,
                    case_sets({"structure.initial_condition=\"first_bending_mode\"",
                               "structure.initial_velocity_m_s=0.2", "structure.model=\"linear\""}),
                    "mode");
  Reference ref(c.cfg(), dir / "ref");
  // The reference mode, computed here independently of initial_condition().
  structure::SparseMatrix K = ref.base.make_matrix();
  ref.base.assemble_stiffness(K);
  const structure::Modes modes = structure::lowest_modes(K, ref.M, 1, -1.0);
  const Eigen::VectorXd phi = modes.phi.col(0);
  const Eigen::VectorXd& v0 = ref.ic.v0;
  ASSERT_EQ(v0.size(), phi.size());
  // v0 = a phi: the M-orthogonal remainder vanishes (to the Lanczos round-off).
  const double a = phi.dot(ref.M * v0);
  EXPECT_LT((v0 - a * phi).norm(), 1e-10 * v0.norm());
  double peak = 0.0;
  const auto& dofs = ref.base.dofs();
  for (int v = 0; v < ref.base.mesh().n_nodes(); ++v)
    if (const int e = dofs.equation(v, 2); e >= 0 && std::abs(v0(e)) > std::abs(peak)) peak = v0(e);
  EXPECT_NEAR(peak, v_max, 1e-15 * v_max) << "largest |v_z| is the requested one, positive";
  EXPECT_NEAR(ref.ic.mode_frequency_hz, 19.099, 0.001) << "coarse matched mesh f1, docs/structure.md table";
  c.init();
  const auto p0 = uniform(c.n(), 0.0);
  const Answer node = c.subiterate(1, 1, p0);
  expect_same(node, ref.subiterate(p0), "first step from the mode velocity");
  // One mode of the linear model: the modal SDOF of average acceleration from a0 = 0 gives exactly
  // u1 = dt v0 / (1 + (omega dt)^2 / 4) (u1 = dt v0 + dt^2/4 a1, a1 = -omega^2 u1).
  const double omega_dt = 2.0 * std::acos(-1.0) * ref.ic.mode_frequency_hz * kDt;
  const double u1 = v_max * kDt / (1.0 + 0.25 * omega_dt * omega_dt);
  EXPECT_NEAR(max_uz(node), u1, 1e-6 * u1);
  c.stop(0);
  EXPECT_EQ(c.wait(), 0) << c.log();
  EXPECT_NE(c.log().find("initial condition: velocity in the lowest mode of the linear model, 19.09"),
            std::string::npos)
      << c.log();
  fs::remove_all(dir);
}

// The checkpoint file's checks, in process (no DDS): hash, model and step, a missing, cut-off
// or edited file (checksum), and the exact restore.
TEST(StructureNodeCheckpointFile, ChecksTheCaseAndRestoresExactly) {
  const fs::path dir = test_dir();
  fs::remove_all(dir);
  const config::CaseConfig cfg = config::load_case_config(kCase, case_sets());
  Reference ref(cfg, dir / "ref");
  const auto p = uniform(357, 300.0);
  ref.subiterate(p);
  ref.stepper->commit();
  const std::string path = structure::checkpoint_path(dir.string(), 1);
  EXPECT_EQ(path, (dir / "checkpoints" / "structure_node_step_000001.bin").string());
  const structure::CheckpointTag tag{cfg.hash_hex(), cfg.structure.model, 1};
  structure::write_node_checkpoint(path, *ref.stepper, tag);
  for (const auto& e : fs::directory_iterator(dir / "checkpoints")) EXPECT_EQ(e.path(), fs::path(path)) << "left behind";
  auto error_of = [&](const std::string& file, structure::CheckpointTag want) {
    structure::StructuralStepper st(ref.model, ref.M, 0.0, 0.0, structure::newton_options(cfg.structure));
    try {
      structure::restore_node_checkpoint(file, st, want);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(path, tag), "");
  auto other = tag;
  other.config_hash = "0123456789abcdef";
  EXPECT_NE(error_of(path, other).find("written with case configuration hash " + tag.config_hash), std::string::npos);
  other = tag;
  other.model = "von-karman";
  EXPECT_NE(error_of(path, other).find("of the corotational model, this run uses von-karman"), std::string::npos);
  other = tag;
  other.step = 2;
  EXPECT_NE(error_of(structure::checkpoint_path(dir.string(), 2), other).find("structure_node_step_000002.bin: no such file"), std::string::npos);
  EXPECT_NE(error_of(path, other).find("holds step 1, not 2"), std::string::npos);
  const fs::path cut = dir / "cut.bin";
  fs::copy_file(path, cut);
  fs::resize_file(cut, fs::file_size(path) - 9);
  EXPECT_NE(error_of(cut.string(), tag).find("cut.bin: cut off or damaged"), std::string::npos);
  // An edited displacement (one byte of the state) is refused by the checksum.
  const fs::path edited = dir / "edited.bin";
  {
    std::ifstream in(path, std::ios::binary);
    std::string b((std::istreambuf_iterator<char>(in)), {});
    b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x40);
    std::ofstream(edited, std::ios::binary | std::ios::trunc) << b;
  }
  EXPECT_NE(error_of(edited.string(), tag).find("edited.bin: checksum mismatch"), std::string::npos);
  // Exact restore: the next step from the restored state equals the next step of the original.
  structure::StructuralStepper st(ref.model, ref.M, 0.0, 0.0, structure::newton_options(cfg.structure));
  structure::restore_node_checkpoint(path, st, tag);
  EXPECT_EQ(st.committed().step, 1);
  EXPECT_TRUE(st.committed().s.q == ref.stepper->committed().s.q && st.committed().v == ref.stepper->committed().v &&
              st.committed().a == ref.stepper->committed().a);
  fs::remove_all(dir);
}
