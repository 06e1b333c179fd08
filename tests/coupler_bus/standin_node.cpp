// coupler_bus_standin: an ANALYTIC STAND-IN for fluid_node and structure_node in the "coupled"
// bus mode, for testing the coupler's DDS side (coupler_node/coupled_bus.cpp) before the physics
// nodes run that mode. NOT a solver and not physics: a pointwise linear model with a closed-form
// coupled solution, chosen so that plain (omega = 1) iteration diverges.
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
// bus) for S seconds in every SUBITERATE, like a node with a long step.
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
#include <thread>

#include "common/cli/node_main.hpp"
#include "common/io/record_file.hpp"
#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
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

std::vector<double> read_checkpoint(const std::string& path, const std::string& hash, std::int64_t step,
                                    std::size_t n) {
  const auto f = aero::io::RecordFile::read(path, "standin_checkpoint",
                                            "restart from a checkpointed step of this run folder");
  if (f.text("config_hash") != hash)
    f.fail("written with case configuration hash " + f.text("config_hash") + ", this run has " + hash);
  if (f.integer("step") != step)
    f.fail("step " + std::to_string(f.integer("step")) + ", expected step " + std::to_string(step));
  return f.reals("state", static_cast<long long>(n));
}

int run(const aero::cli::NodeArgs& args, const aero::config::CaseConfig& cfg) {
  using namespace aero;
  using namespace aero::transport;
  const std::string role = args.value("role");
  if (role != "fluid" && role != "structure") throw cli::UsageError("--role must be fluid or structure");
  const bool fluid = role == "fluid";
  const std::string me = fluid ? kFluidNode : kStructureNode;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, me, "coupled");
  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  auto& mesh_out =
      session.writer<InterfaceMesh>(fluid ? topics::kFluidMesh : topics::kStructureMesh, QosKind::latched, {{kCouplerNode}});
  Reader<Displacement>* d_in = nullptr;
  Writer<SurfacePressure>* p_out = nullptr;
  Reader<StructuralLoads>* l_in = nullptr;
  Writer<Displacement>* d_out = nullptr;
  if (fluid) {
    d_in = &session.reader<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kCouplerNode}});
    p_out = &session.writer<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kCouplerNode}});
  } else {
    l_in = &session.reader<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kCouplerNode}});
    d_out = &session.writer<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kCouplerNode}});
  }
  try {
    link.join();
    InterfaceMesh mesh = bus::check::structure_mesh(cfg);
    if (fluid) {
      if (args.has("coincident")) {
        InterfaceMesh r = mesh;  // the same points, numbered backwards
        const std::size_t n = mesh.n_points();
        for (std::size_t i = 0; i < n; ++i)
          for (int c = 0; c < 3; ++c) r.coordinates_m[3 * i + c] = mesh.coordinates_m[3 * (n - 1 - i) + c];
        r.quads.clear();
        mesh = r;
      } else {
        mesh = bus::check::fluid_mesh(cfg);
      }
    }
    mesh.header = session.header(0, 0, 0.0);
    mesh_out.write(mesh);
    const std::size_t n = mesh.n_points();
    log::info("analytic stand-in (NOT a solver) for ", me, ": ", n, " interface points");
    int checkpoints = 0;
    const double memory = !fluid && args.has("memory") ? std::stod(args.value("memory")) : 0.0;
    // The committed state (structure: u_z per node; fluid: the last committed pressure jumps,
    // kept only to be checkpointed) and the working state of the current step.
    std::vector<double> committed(n, 0.0), working(n, 0.0);
    const int nan_at = fluid && args.has("nan-at-step") ? args.integer("nan-at-step") : -1;
    const int die_at = args.has("die-at-step") ? args.integer("die-at-step") : -1;
    const int delay_ms = args.has("delay-ms") ? args.integer("delay-ms") : 0;
    const double busy_s = args.has("busy-s") ? std::stod(args.value("busy-s")) : 0.0;
    for (;;) {
      const Command c = link.next_command();
      const std::int32_t step = c.header.step, sub = c.header.subiteration;
      switch (c.kind) {
        case CommandKind::init: link.report(c, NodeState::ready); break;
        case CommandKind::restart:
          committed = read_checkpoint(checkpoint_file(setup.run_dir, me, step), cfg.restart_hash_hex(), step, n);
          log::info("stand-in restarted from step ", step);
          link.report(c, NodeState::ready);
          break;
        case CommandKind::subiterate: {
          if (step == die_at) {
            log::info("stand-in killing itself (SIGKILL) at step ", step, " as --die-at-step asks");
            std::raise(SIGKILL);
          }
          if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
          if (busy_s > 0.0) {
            log::info("stand-in computing step ", step, " subiteration ", sub, " for ", busy_s, " s (--busy-s)");
            volatile double x = 1.0;
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(busy_s);
            while (std::chrono::steady_clock::now() < until) x = x * 1.0000001 + 1e-9;
          }
          if (fluid) {
            const Displacement d = session.await(*d_in, {step, sub, kCouplerNode}, setup.timeout_s, "displacement");
            if (d.translation_m.size() != 3 * n) throw std::runtime_error("displacement of the wrong size");
            SurfacePressure p;
            p.pressure_jump_pa.resize(n);
            const double forcing = kQ0 * std::sin(2.0 * std::acos(-1.0) * kF * c.header.time_s);
            for (std::size_t i = 0; i < n; ++i) p.pressure_jump_pa[i] = forcing - kKf * d.translation_m[3 * i + 2];
            if (step == nan_at) p.pressure_jump_pa[n / 2] = std::nan("");
            for (std::size_t i = 0; i < n; ++i)
              if (!std::isfinite(p.pressure_jump_pa[i]))
                throw std::runtime_error(
                    "fluid_node (stand-in): NaN pressure jump at step " + std::to_string(step) + ", subiteration " +
                    std::to_string(sub) + ", fluid point " + std::to_string(i) + " at (" +
                    std::to_string(mesh.coordinates_m[3 * i]) + ", " + std::to_string(mesh.coordinates_m[3 * i + 1]) +
                    ", " + std::to_string(mesh.coordinates_m[3 * i + 2]) + ") m (the flow diverged there; reduce dt)");
            working = p.pressure_jump_pa;
            p.header = session.header(step, sub, c.header.time_s);
            p_out->write(p);
            link.report(c, NodeState::subiterated, "", 0.0, 1);
          } else {
            const StructuralLoads l = session.await(*l_in, {step, sub, kCouplerNode}, setup.timeout_s, "loads");
            if (l.pressure_jump_pa.size() != n) throw std::runtime_error("loads of the wrong size");
            Displacement d;
            d.translation_m.assign(3 * n, 0.0);
            for (std::size_t i = 0; i < n; ++i) {
              working[i] = kC * l.pressure_jump_pa[i] + memory * committed[i];
              d.translation_m[3 * i + 2] = working[i];
            }
            d.header = session.header(step, sub, c.header.time_s);
            d_out->write(d);
            link.report(c, NodeState::subiterated, "", 0.0, 1);
          }
          break;
        }
        case CommandKind::commit:
          committed = working;
          link.report(c, NodeState::committed);
          break;
        case CommandKind::checkpoint:
          write_checkpoint(checkpoint_file(setup.run_dir, me, step), cfg.restart_hash_hex(), step, committed);
          ++checkpoints;
          link.report(c, NodeState::checkpointed);
          break;
        case CommandKind::stop:
          link.report(c, NodeState::stopped);
          link.flush(setup.timeout_s);
          log::info("stand-in stopping; ", checkpoints, " checkpoints");
          return 0;
        default: throw std::runtime_error(std::string("the stand-in does not implement ") + to_string(c.kind));
      }
    }
  } catch (const RunAborted&) {
    throw;
  } catch (const PeerLost&) {
    throw;
  } catch (const std::exception& e) {
    link.report_failure(e.what());
    throw;
  }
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
                               {"busy-s", true, "compute (off the bus) S seconds in every SUBITERATE"}},
                              run);
}
