// structure_node, bus mode "coupled": the structural half of the partitioned coupling.
//
//   join -> InterfaceMesh (the structural mesh nodes, step 0)
//   INIT        model, mass, Rayleigh damping, initial condition ([structure]), the lowest mode
//               shapes to structure_modes.vtu -> READY
//   RESTART k   the committed state of step k from checkpoints/structure_node_step_<k>.bin
//               (config hash, model and step checked) -> READY
//   SUBITERATE  StructuralLoads(step, p): pressure jump p_lower - p_upper at each node [Pa],
//               +z positive; Newmark step n -> n+1 from the committed state n (any number of
//               times, bitwise identical for identical loads); Displacement(step, p) of each
//               node (translation [m], rotation vector [rad]) -> SUBITERATED (residual: final
//               Newton force residual [N], iterations: Newton iterations)
//   COMMIT      step n+1 becomes the committed state -> COMMITTED; VTK every vtk_interval (and wing.pvd)
//   CHECKPOINT  the committed state to checkpoints/structure_node_step_<n>.bin -> CHECKPOINTED
//   STOP        -> STOPPED, return 0
// SUBITERATED, COMMITTED and CHECKPOINTED carry the node's timing record in their message
// (common/timing/timing_record.hpp: wait_s, work_s; a subiteration adds Newton's assembly_s,
// factorization_s, solve_s and factorizations).
// Any failure (Newton, non-finite loads or results, a command out of order): FAILED with the
// node, step, subiteration and what to do, then the exception leaves (non-zero exit).
// The StructuralStepper (core/structural_stepper.hpp) does the physics; the command loop and its
// rules are idl/support/node_command_loop.hpp; this file wires the one to the other.
#include "structure_node/coupled_bus.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "common/config/restart_record.hpp"
#include "common/io/atomic_file.hpp"
#include "common/error/failure.hpp"
#include "structure_node/initial_condition.hpp"
#include "common/log/log.hpp"
#include "structure_node/model_setup.hpp"
#include "structure_node/node_checkpoint.hpp"
#include "structure_node/core/structural_stepper.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/node_command_loop.hpp"
#include "structure_node/core/surface_strain.hpp"
#include "common/timing/timing_record.hpp"
#include "idl/transport/coupling.hpp"
#include "common/vtk/pvd_collection.hpp"
#include "structure_node/io/vtu_writer.hpp"

namespace aero::structure {

namespace {

inline constexpr const char* kMode = "coupled";
inline constexpr int kModeShapes = 6;  ///< mode shapes written at INIT (structure_modes.vtu)

/// An error of the command (step, subiteration) of this node, with its context.
Failure failure(std::int32_t step, std::int32_t sub, const std::string& what, ExitCode kind = ExitCode::protocol) {
  return Failure(kind, transport::kStructureNode, step, sub, what);
}

transport::InterfaceMesh interface_mesh(const ShellMesh& m) {
  transport::InterfaceMesh out;
  const int n = m.n_nodes();
  out.point_ids.resize(static_cast<std::size_t>(n));
  out.coordinates_m.resize(static_cast<std::size_t>(3 * n));
  for (int v = 0; v < n; ++v) {
    out.point_ids[static_cast<std::size_t>(v)] = v;
    for (int c = 0; c < 3; ++c) out.coordinates_m[static_cast<std::size_t>(3 * v + c)] = m.nodes_m[v](c);
  }
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) out.quads.push_back(q[static_cast<std::size_t>(k)]);
  return out;
}

/// The deformed wing of the committed state with its displacement and rotation, the last
/// pressure jump (point data) and its strain (cell data, surface_strain.hpp), to
/// RUN_DIR/structure_step_<n, 6 digits>.vtu; then RUN_DIR/wing.pvd, the collection of those files
/// with their physical times (ParaView opens the series as one animation).
void write_step_vtu(const std::string& run_dir, const ShellMesh& mesh, const DynamicState& d,
                    const Eigen::VectorXd& pressure_pa, double thickness_m, double dt_s) {
  ShellMesh deformed = mesh;
  for (int v = 0; v < mesh.n_nodes(); ++v) deformed.nodes_m[v] += d.s.q.segment<3>(6 * v);
  std::vector<io::VtuField> fields = io::displacement_fields("", d.s.q);
  fields.push_back({"pressure_jump_pa", 1, std::vector<double>(pressure_pa.data(), pressure_pa.data() + pressure_pa.size())});
  const std::vector<ElementStrain> strain = element_strains(mesh, d.s.q, thickness_m);
  io::VtuField membrane{"membrane_strain", 3, {}}, curvature{"curvature_per_m", 3, {}},
      surface{"surface_strain_equivalent", 1, {}};
  for (const auto& e : strain) {
    for (int c = 0; c < 3; ++c) {
      membrane.values.push_back(e.membrane(c));
      curvature.values.push_back(e.curvature(c));
    }
    surface.values.push_back(e.surface_equivalent);
  }
  char name[64];
  std::snprintf(name, sizeof name, "/structure_step_%06ld.vtu", d.step);
  io::write_vtu(run_dir + name, deformed, fields, {membrane, curvature, surface});
  ::aero::io::write_file_atomic(run_dir + "/wing.pvd",
                                vtk::collection_text(vtk::scan_series(run_dir, "structure_step_", ".vtu", d.step, dt_s)));
}

/// The structure under the coupler's commands (node_command_loop.hpp checks their order).
class CoupledStructure final : public bus::CoupledNode<transport::StructuralLoads, transport::Displacement> {
 public:
  CoupledStructure(const cli::NodeArgs& args, const config::CaseConfig& cfg, std::string run_dir)
      : cfg_(cfg),
        sc_(cfg.structure),
        run_dir_(std::move(run_dir)),
        model_kind_(model_name(args, cfg)),
        base_(build_model(cfg, run_dir_)),
        model_(base_, model_kind_from_name(model_kind_)),
        M_(base_.make_matrix()),
        damping_(rayleigh(sc_)),
        scheme_(time_integration(sc_)),
        newton_(newton_options(sc_)),
        n_(base_.mesh().n_nodes()),
        tag_{cfg.restart_hash_hex(), model_kind_, 0},
        pressure_(n_),
        translation_(3 * n_),
        rotation_(3 * n_) {
    base_.assemble_mass(M_);
    log::info("structure model ", model_kind_, ": ", n_, " nodes, ", model_.n_free(), " free DOFs; Newton tolerance ",
              newton_.force_tol, " (force), ", newton_.energy_tol, " (energy), at most ", newton_.max_iterations,
              " iterations, ", newton_.tangent == TangentKind::consistent ? "consistent tangent with the follower-load stiffness" : "symmetric tangent");
  }

  transport::InterfaceMesh mesh() override {
    log::info("structure mesh: ", n_, " nodes, ", base_.mesh().n_elements(), " quads");
    return interface_mesh(base_.mesh());
  }

  void init() override {
    // The lowest mode shapes of the undeformed wing, for ParaView (structure_modes.vtu).
    (void)write_mode_shapes(base_, kModeShapes, run_dir_);
    const InitialCondition ic = initial_condition(sc_, base_, M_);
    stepper_ = std::make_unique<StructuralStepper>(model_, M_, damping_.alpha_per_s, damping_.beta_s, newton_,
                                                   ic.velocity(), scheme_);
  }

  void restart(std::int32_t step) override {
    auto st = std::make_unique<StructuralStepper>(model_, M_, damping_.alpha_per_s, damping_.beta_s, newton_, nullptr,
                                                  scheme_);
    CheckpointTag want = tag_;
    want.step = step;
    const std::string path = checkpoint_path(run_dir_, step);
    try {
      restore_node_checkpoint(path, *st, want, [&](const std::string& written, std::string& why) {
        const config::OtherRestartHash j = config::judge_restart_hash(cfg_, run_dir_, written);
        why = j.why;
        if (j.accepted) log::warn("RESTART: ", path, " has restart hash ", written, ": ", j.why, ": continued");
        return j.accepted;
      });
    } catch (const std::exception& e) {
      throw failure(step, 0, std::string("RESTART: ") + e.what(), ExitCode::input);
    }
    stepper_ = std::move(st);
    committed_ = step;
    log::info("restarted from ", path, ": step ", step, ", t = ", stepper_->committed().time_s, " s");
  }

  bus::SubiterationAnswer subiterate(const transport::Command& c, bus::SubiterationKind, const transport::StructuralLoads& loads,
                                     transport::Displacement& out, timing::NodeTimer& timer) override {
    const std::int32_t step = c.header.step, sub = c.header.subiteration;
    const ShellMesh& mesh = base_.mesh();
    if (loads.pressure_jump_pa.size() != static_cast<std::size_t>(n_))
      throw failure(step, sub, "StructuralLoads with " + std::to_string(loads.pressure_jump_pa.size()) + " pressure values for " + std::to_string(n_) + " structure nodes");
    int bad = -1, n_bad = 0;
    for (int v = 0; v < n_; ++v) {
      pressure_(v) = loads.pressure_jump_pa[static_cast<std::size_t>(v)];
      if (!std::isfinite(pressure_(v)) && n_bad++ == 0) bad = v;
    }
    if (bad >= 0) {
      const Eigen::Vector3d& x = mesh.nodes_m[bad];
      std::ostringstream o;
      o << "the pressure jump from the coupler is not finite (" << pressure_(bad) << " Pa) at structure node "
        << bad << " (" << x.x() << ", " << x.y() << ", " << x.z() << ") m and " << n_bad - 1
        << " other nodes: the fluid solution or the mapping produced NaN; look at the fluid_node log";
      throw failure(step, sub, o.str(), ExitCode::numerical);
    }
    StepStatus status;
    try {
      status = stepper_->subiterate(c.dt_s, pressure_);
    } catch (const std::exception& e) {
      throw failure(step, sub, std::string(e.what()) + ". Try a smaller [coupler] dt_s, [structure] follower_load_stiffness = true "
                                                       "(the pressure's load stiffness in the tangent), or a larger "
                                                       "newton_max_iterations; check that the loads are physical",
                    ExitCode::numerical);
    }
    stepper_->nodal_motion(translation_, rotation_);
    out.translation_m.assign(translation_.data(), translation_.data() + translation_.size());
    out.rotation_rad.assign(rotation_.data(), rotation_.data() + rotation_.size());
    timer.stage("assembly_s", status.assembly_s);
    timer.stage("factorization_s", status.factorization_s);
    timer.stage("solve_s", status.solve_s);
    timer.stage("factorizations", status.factorizations);
    log::debug("step ", step, " subiteration ", sub, ": ", status.newton_iterations, " Newton iterations, |r| = ",
               status.residual_n, " N");
    ++subiterations_;
    newton_total_ += status.newton_iterations;
    return {status.residual_n, status.newton_iterations};
  }

  void commit(std::int32_t step) override {
    stepper_->commit();
    committed_ = step;
    const DynamicState& d = stepper_->committed();
    if (sc_.vtk_interval > 0 && committed_ % sc_.vtk_interval == 0)
      write_step_vtu(run_dir_, base_.mesh(), d, pressure_, sc_.thickness_m, cfg_.coupler.dt_s);
    double uz_max = 0.0;
    for (int v = 0; v < n_; ++v) uz_max = std::max(uz_max, std::abs(d.s.q(6 * v + 2)));
    if (committed_ % 50 == 0)
      log::info("step ", committed_, "  t = ", d.time_s, " s  max |u_z| = ", uz_max, " m  (", subiterations_,
                " subiterations, ", newton_total_, " Newton iterations so far, ", wall_s(), " s)");
    else
      log::debug("step ", committed_, "  t = ", d.time_s, " s  max |u_z| = ", uz_max, " m");
  }

  void checkpoint(std::int32_t step) override {
    CheckpointTag t = tag_;
    t.step = step;
    const std::string path = checkpoint_path(run_dir_, step);
    write_node_checkpoint(path, *stepper_, t);
    stepper_->checkpointed();  // a restart from it repeats this run exactly
    ++checkpoints_;
    log::info("checkpoint of step ", step, " written to ", path);
  }

  std::string summary() override {
    std::ostringstream msg;
    msg << model_kind_ << " structure: committed through step " << committed_ << "; this process: " << subiterations_
        << " subiterations, " << newton_total_ << " Newton iterations, " << checkpoints_ << " checkpoints, " << wall_s()
        << " s";
    return msg.str();
  }

 private:
  [[nodiscard]] double wall_s() const { return std::chrono::duration<double>(Clock::now() - t_start_).count(); }

  using Clock = std::chrono::steady_clock;
  const config::CaseConfig& cfg_;
  const config::StructureSection& sc_;
  std::string run_dir_;
  std::string model_kind_;
  // The model first (its mesh is the interface mesh); the initial state at INIT / RESTART.
  LinearShellModel base_;
  NonlinearShellModel model_;
  SparseMatrix M_;
  RayleighDamping damping_;
  TimeIntegration scheme_;
  NewtonOptions newton_;
  int n_;
  CheckpointTag tag_;
  std::unique_ptr<StructuralStepper> stepper_;
  Eigen::VectorXd pressure_, translation_, rotation_;
  long committed_ = 0;
  long subiterations_ = 0, newton_total_ = 0, checkpoints_ = 0;
  Clock::time_point t_start_ = Clock::now();
};

}  // namespace

int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  using namespace transport;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kStructureNode, kMode);
  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  const bus::NodeTopics<StructuralLoads, Displacement> endpoints{
      session.writer<InterfaceMesh>(topics::kStructureMesh, QosKind::latched, {{kCouplerNode}}),
      session.reader<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kCouplerNode}}),
      session.writer<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kCouplerNode}}),
      "the loads on the structure nodes"};
  return bus::run_command_loop<StructuralLoads, Displacement>(
      session, link, endpoints,
      [&] { return std::make_unique<CoupledStructure>(args, cfg, setup.run_dir); }, kStructureNode,
      cfg.coupler.dt_s, cfg.file);
}

}  // namespace aero::structure
