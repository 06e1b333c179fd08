// coupler_bus_standin: an ANALYTIC STAND-IN for fluid_node and structure_node in the "coupled"
// bus mode, for testing the coupler's DDS side (coupler_node/coupled_bus.cpp), its restart and the
// launch scripts against a known coupled solution. NOT a solver and not physics: a pointwise linear model with a closed-form
// coupled solution, chosen so that plain (omega = 1) iteration diverges.
// It runs the physics nodes' command loop (idl/support/node_command_loop.hpp: the protocol rules,
// the timing records, SIGTERM between commands and the FAILED reports of fluid_node and
// structure_node) with this model where they have their solver.
//   --role structure:  u_z = c p_s at every structure node      (c = 1e-6 m/Pa, "flexibility")
//   --role fluid:      p = q0 sin(2 pi f t) - k_f u_z at every fluid point
//                      (q0 = 1000 Pa, f = 50 Hz, k_f = 1.5e6 Pa/m; c k_f = 1.5 > 1)
// Coupled solution of step n+1 (t = (n+1) dt), uniform over the wing:
//   u_z = c q0 sin(2 pi f t) / (1 + c k_f).
// With --memory b (structure, default 0) the structure keeps its committed state:
//   u_z^{n+1} = c p_s + b u_z^n,
// so that a restart is only right when the node reloads the committed u_z^n of the step.
// CHECKPOINT(n) writes <run_dir>/checkpoints/<node>_step_<n, 6 digits>.bin, a record file
// (io/record_file.hpp) of kind "standin_checkpoint": config_hash, step, state (committed u_z per
// node, the fluid's last committed pressure jumps)
// RESTART(k) reads it back, and answers FAILED naming the file when it is missing or was
// written for another case (hash), step or size.
// Faults, for the fault tests: --nan-at-step N (fluid) makes the pressure at the middle point NaN
// at step N, which the stand-in detects and reports as FAILED naming the step, subiteration and
// point (as the real fluid node must); --die-at-step N kills the stand-in (SIGKILL, no goodbye)
// at its first SUBITERATE of step N. --delay-ms N sleeps N ms at each SUBITERATE (a run that
// lasts long enough to watch its progress); --busy-s S computes (spins on the CPU, off the
// bus) for S seconds in every SUBITERATE, like a node with a long step. --exit-after-stop N
// ends the process with exit code N after a clean STOP (a node that fails after the coupler
// completed the run, e.g. in its own last outputs).
// The structure node publishes the shared wing-surface points (transport check's structure mesh);
// the fluid node publishes the transport check's placeholder plane (not coincident: TPS mapping)
// or, with --coincident, the structure's points in reverse order (identity mapping).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "common/cli/node_main.hpp"
#include "common/config/restart_record.hpp"
#include "common/io/record_file.hpp"
#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/node_command_loop.hpp"
#include "idl/support/transport_check.hpp"
#include "idl/transport/coupling.hpp"

namespace {

constexpr double kC = 1e-6, kQ0 = 1000.0, kF = 50.0, kKf = 1.5e6;

std::string checkpoint_file(const std::string& run_dir, const std::string& node, int step) {
  char name[32];
  std::snprintf(name, sizeof name, "_step_%06d.bin", step);
  return run_dir + "/checkpoints/" + node + name;
}

void write_checkpoint(const std::string& path, const std::string& hash, std::int64_t step,
                      const std::vector<double>& state) {
  aero::io::RecordWriter w(path, "standin_checkpoint");
  w.put_text("config_hash", hash);
  w.put("step", step);
  w.put_array("state", state);
  w.commit();
}

std::vector<double> read_checkpoint(const std::string& path, const aero::config::CaseConfig& cfg,
                                    const std::string& run_dir, std::int64_t step, std::size_t n) {
  const auto f = aero::io::RecordFile::read(path, "standin_checkpoint",
                                            "restart from a checkpointed step of this run folder");
  const std::string hash = cfg.restart_hash_hex(), written = f.text("config_hash");
  if (written != hash) {  // the rule of the real nodes (config/restart_record.hpp)
    const aero::config::OtherRestartHash j = aero::config::judge_restart_hash(cfg, run_dir, written);
    if (!j.accepted) f.fail("written with case configuration hash " + written + ", this run has " + hash + ": " + j.why);
    aero::log::warn("RESTART: ", path, " has restart hash ", written, ": ", j.why, ": continued");
  }
  if (f.integer("step") != step)
    f.fail("step " + std::to_string(f.integer("step")) + ", expected step " + std::to_string(step));
  return f.reals("state", static_cast<long long>(n));
}

/// The interface mesh a stand-in publishes (see the top of the file).
aero::transport::InterfaceMesh standin_mesh(const aero::cli::NodeArgs& args, const aero::config::CaseConfig& cfg,
                                            bool fluid) {
  using aero::transport::InterfaceMesh;
  const InterfaceMesh structure = aero::bus::check::structure_mesh(cfg);
  if (!fluid) return structure;
  if (!args.has("coincident")) return aero::bus::check::fluid_mesh(cfg);
  InterfaceMesh r = structure;  // the same points, numbered backwards
  const std::size_t n = structure.n_points();
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) r.coordinates_m[3 * i + c] = structure.coordinates_m[3 * (n - 1 - i) + c];
  r.quads.clear();
  return r;
}

/// A stand-in under the shared command loop of the physics nodes (idl/support/node_command_loop.hpp,
/// with its protocol rules, timing records and SIGTERM handling): In/Out are the fluid's
/// Displacement/SurfacePressure or the structure's StructuralLoads/Displacement.
template <class In, class Out>
class StandIn final : public aero::bus::CoupledNode<In, Out> {
 public:
  StandIn(const aero::cli::NodeArgs& args, const aero::config::CaseConfig& cfg, std::string me, std::string run_dir,
          bool fluid)
      : cfg_(cfg), me_(std::move(me)), run_dir_(std::move(run_dir)), mesh_(standin_mesh(args, cfg, fluid)) {
    n_ = mesh_.n_points();
    committed_.assign(n_, 0.0);
    working_.assign(n_, 0.0);
    memory_ = !fluid && args.has("memory") ? std::stod(args.value("memory")) : 0.0;
    nan_at_ = fluid && args.has("nan-at-step") ? args.integer("nan-at-step") : -1;
    die_at_ = args.has("die-at-step") ? args.integer("die-at-step") : -1;
    delay_ms_ = args.has("delay-ms") ? args.integer("delay-ms") : 0;
    busy_s_ = args.has("busy-s") ? std::stod(args.value("busy-s")) : 0.0;
    aero::log::info("analytic stand-in (NOT a solver) for ", me_, ": ", n_, " interface points");
  }

  aero::transport::InterfaceMesh mesh() override { return mesh_; }
  void init() override {}
  void restart(std::int32_t step) override {
    committed_ = read_checkpoint(checkpoint_file(run_dir_, me_, step), cfg_, run_dir_, step, n_);
    aero::log::info("stand-in restarted from step ", step);
  }
  aero::bus::SubiterationAnswer subiterate(const aero::transport::Command& c, aero::bus::SubiterationKind, const In& in,
                                           Out& out, aero::timing::NodeTimer&) override {
    const std::int32_t step = c.header.step, sub = c.header.subiteration;
    if (step == die_at_) {
      aero::log::info("stand-in killing itself (SIGKILL) at step ", step, " as --die-at-step asks");
      std::raise(SIGKILL);
    }
    if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
    if (busy_s_ > 0.0) {
      aero::log::info("stand-in computing step ", step, " subiteration ", sub, " for ", busy_s_, " s (--busy-s)");
      volatile double x = 1.0;
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(busy_s_);
      while (std::chrono::steady_clock::now() < until) x = x * 1.0000001 + 1e-9;
    }
    answer(c, in, out);
    return {0.0, 1};
  }
  void commit(std::int32_t) override { committed_ = working_; }
  void checkpoint(std::int32_t step) override {
    write_checkpoint(checkpoint_file(run_dir_, me_, step), cfg_.restart_hash_hex(), step, committed_);
    ++checkpoints_;
  }
  std::string summary() override { return "stand-in: " + std::to_string(checkpoints_) + " checkpoints"; }

 private:
  /// The fluid: p = q0 sin(2 pi f t) - k_f u_z at every point.
  void answer(const aero::transport::Command& c, const aero::transport::Displacement& d,
              aero::transport::SurfacePressure& p) {
    const std::int32_t step = c.header.step, sub = c.header.subiteration;
    if (d.translation_m.size() != 3 * n_) throw std::runtime_error("displacement of the wrong size");
    p.pressure_jump_pa.resize(n_);
    const double forcing = kQ0 * std::sin(2.0 * std::acos(-1.0) * kF * c.header.time_s);
    for (std::size_t i = 0; i < n_; ++i) p.pressure_jump_pa[i] = forcing - kKf * d.translation_m[3 * i + 2];
    if (step == nan_at_) p.pressure_jump_pa[n_ / 2] = std::nan("");
    for (std::size_t i = 0; i < n_; ++i)
      if (!std::isfinite(p.pressure_jump_pa[i]))
        throw std::runtime_error("fluid_node (stand-in): NaN pressure jump at step " + std::to_string(step) +
                                 ", subiteration " + std::to_string(sub) + ", fluid point " + std::to_string(i) + " at (" +
                                 std::to_string(mesh_.coordinates_m[3 * i]) + ", " +
                                 std::to_string(mesh_.coordinates_m[3 * i + 1]) + ", " +
                                 std::to_string(mesh_.coordinates_m[3 * i + 2]) +
                                 ") m (the flow diverged there; reduce dt)");
    working_ = p.pressure_jump_pa;
  }
  /// The structure: u_z = c p_s + b u_z(committed) at every node.
  void answer(const aero::transport::Command&, const aero::transport::StructuralLoads& l,
              aero::transport::Displacement& d) {
    if (l.pressure_jump_pa.size() != n_) throw std::runtime_error("loads of the wrong size");
    d.translation_m.assign(3 * n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
      working_[i] = kC * l.pressure_jump_pa[i] + memory_ * committed_[i];
      d.translation_m[3 * i + 2] = working_[i];
    }
  }

  const aero::config::CaseConfig& cfg_;
  std::string me_, run_dir_;
  aero::transport::InterfaceMesh mesh_;
  std::size_t n_ = 0;
  // The committed state (structure: u_z per node; fluid: the last committed pressure jumps, kept
  // only to be checkpointed) and the working state of the current step.
  std::vector<double> committed_, working_;
  double memory_ = 0.0, busy_s_ = 0.0;
  int nan_at_ = -1, die_at_ = -1, delay_ms_ = 0, checkpoints_ = 0;
};

/// The stand-in of one role on the bus: it receives In on `in_topic` and answers Out on `out_topic`.
template <class In, class Out>
int run_role(const aero::cli::NodeArgs& args, const aero::config::CaseConfig& cfg, bool fluid, const char* mesh_topic,
             const char* in_topic, const char* out_topic, const char* in_what) {
  using namespace aero;
  using namespace aero::transport;
  const std::string me = fluid ? kFluidNode : kStructureNode;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, me, "coupled");
  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  const bus::NodeTopics<In, Out> endpoints{session.writer<InterfaceMesh>(mesh_topic, QosKind::latched, {{kCouplerNode}}),
                                           session.reader<In>(in_topic, QosKind::bulk, {{kCouplerNode}}),
                                           session.writer<Out>(out_topic, QosKind::bulk, {{kCouplerNode}}), in_what};
  return bus::run_command_loop<In, Out>(
      session, link, endpoints, [&] { return std::make_unique<StandIn<In, Out>>(args, cfg, me, setup.run_dir, fluid); },
      me, cfg.coupler.dt_s, cfg.file);
}

int run(const aero::cli::NodeArgs& args, const aero::config::CaseConfig& cfg) {
  using namespace aero::transport;
  const std::string role = args.value("role");
  if (role != "fluid" && role != "structure") throw aero::cli::UsageError("--role must be fluid or structure");
  const int rc = role == "fluid" ? run_role<Displacement, SurfacePressure>(args, cfg, true, topics::kFluidMesh,
                                                                           topics::kFluidDisplacement,
                                                                           topics::kFluidPressure, "displacement")
                                 : run_role<StructuralLoads, Displacement>(args, cfg, false, topics::kStructureMesh,
                                                                           topics::kStructureLoads,
                                                                           topics::kStructureDisplacement, "loads");
  if (rc == 0 && args.has("exit-after-stop")) {
    const int code = args.integer("exit-after-stop");
    aero::log::error("stand-in failing with exit code ", code, " after the run as --exit-after-stop asks");
    return code;
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  return aero::cli::node_main("coupler_bus_standin", argc, argv,
                              {{"role", true, "fluid | structure"},
                               {"coincident", false, "fluid: publish the structure's points"},
                               {"memory", true, "structure: u_z = c p + b u_z(committed), this b (default 0)"},
                               {"nan-at-step", true, "fluid: a NaN pressure at step N (reported as FAILED)"},
                               {"die-at-step", true, "SIGKILL itself at step N"},
                               {"delay-ms", true, "sleep N ms at each SUBITERATE"},
                               {"busy-s", true, "compute (off the bus) S seconds in every SUBITERATE"},
                               {"exit-after-stop", true, "exit with code N after a clean STOP"}},
                              run);
}
