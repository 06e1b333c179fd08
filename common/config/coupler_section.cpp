#include "common/config/coupler_section.hpp"

namespace aero::config {

const KeyTable<CouplerSection>& coupler_keys() {
  using S = CouplerSection;
  constexpr Restart may_change = Restart::may_change;
  static const KeyTable<S> t = [] {
    KeyTable<S> k("coupler");
    k.choice("mode", &S::mode, {"coupled", "transport-check"},
             "bus mode of all three nodes: `coupled` the coupling loop (docs/coupling.md section 5); "
             "`transport-check`, only when named, the protocol at full size with synthetic fields (docs/protocol.md): "
             "no physics computed, summary.json says so (`verdict` \"transport check: no physics computed\"). Part "
             "of the configuration hash, so all three nodes run the same mode");
    k.integer("steps", &S::steps, Range::closed(0, 1e8), "-", "number of time steps", may_change);
    k.real("dt_s", &S::dt_s, Range::positive(), "s", "physical time step");
    // --- global subiterations (docs/coupling.md section 2)
    k.integer("min_subiterations", &S::min_subiterations, Range::closed(1, 1000), "-",
              "global subiterations per step, at least");
    k.integer("max_subiterations", &S::max_subiterations, Range::closed(1, 1000), "-",
              "global subiterations per step, at most (the transport check runs exactly this many)", Restart::fixed,
              "[1, 1000], >= min_subiterations");
    k.real("relative_tolerance", &S::relative_tolerance, Range::closed(0.0, 1.0), "-",
           "converged when the interface residual \\|x~ - x\\|_2 / \\|x~\\|_2 <= this; 0 disables it");
    k.real("absolute_tolerance_m", &S::absolute_tolerance_m, Range::closed(0.0, 1.0), "m",
           "... or when \\|x~ - x\\|_rms <= this; 0 disables it (not both 0)");
    k.choice("on_max_subiterations", &S::on_max_subiterations, {"continue", "stop"},
             "at max_subiterations without convergence: commit with a warning, or stop the run (non-zero exit)");
    // --- acceleration and predictor (docs/coupling.md section 3)
    k.choice("acceleration", &S::acceleration, {"constant", "aitken", "iqn-ils"},
             "acceleration of the subiteration (docs/coupling.md section 3)");
    k.real("relaxation", &S::relaxation, Range{0.0, 2.0, true, false}, "-",
           "omega of constant relaxation; first omega of Aitken and of IQN-ILS (before it has columns)");
    k.real("aitken_max_relaxation", &S::aitken_max_relaxation, Range::positive(), "-", "bound on \\|omega\\| of Aitken");
    k.integer("iqn_reuse_steps", &S::iqn_reuse_steps, Range::closed(0, 100), "-",
              "IQN-ILS: past time steps whose columns are reused");
    k.real("iqn_filter_epsilon", &S::iqn_filter_epsilon, Range::open(0.0, 1.0), "-",
           "IQN-ILS QR2 filter: a column with \\|R_ii\\| < eps \\|v_i\\| is dropped");
    k.integer("iqn_max_columns", &S::iqn_max_columns, Range::closed(1, 10000), "-", "IQN-ILS: at most this many columns");
    k.integer("predictor_order", &S::predictor_order, Range::closed(0, 2), "-",
              "extrapolation order of the first subiteration's displacement from the last steps");
    // --- mapping (docs/coupling.md section 1)
    k.choice("mapping", &S::mapping, {"automatic", "identity", "tps", "partition-of-unity"},
             "`automatic`: identity if the meshes are coincident, else the dense thin-plate spline when the source "
             "mesh has at most 2000 points and source x target points are at most 4e6 (its matrix at most 32 MB), "
             "else the partition-of-unity thin-plate spline (docs/coupling.md section 1); `identity` requires "
             "coincident meshes; `tps` always the dense TPS; `partition-of-unity` always the localised one");
    k.integer("pu_points_per_patch", &S::pu_points_per_patch, Range::closed(10, 10000), "-",
              "partition-of-unity mapping: source points a patch is sized to hold; more: closer to the dense "
              "TPS, slower to build and apply (docs/coupling.md, partition of unity)");
    k.real("coincidence_tolerance_m", &S::coincidence_tolerance_m, Range::positive(), "m",
           "points closer than this coincide");
    // --- outputs
    k.integer("checkpoint_interval", &S::checkpoint_interval, Range::closed(0, 1e8), "steps",
              "CHECKPOINT command every this many steps; 0: never", may_change);
    k.integer("restart_step", &S::restart_step, Range::closed(0, 1e8), "steps",
              "> 0: continue the run in `--run-dir` from its checkpoints of this step: RESTART(k) to both nodes "
              "instead of INIT, the coupler's own state from `checkpoints/coupler_node_step_<k>.bin`, `history.csv` "
              "and `iterations.log` cut back to steps 1..k, then steps k+1..`steps`. The checkpoints must exist "
              "(written by `checkpoint_interval`) and carry this case's restart hash; the key itself is left out "
              "of the configuration hash. `scripts/run.sh --restart RUN_DIR --from-step K` sets it; only with "
              "`mode = \"coupled\"`",
              may_change, "[0, steps]");
    k.string("continued_from", &S::continued_from,
             "a continuation: the run folder whose checkpoint set of step `continued_from_step` this run started "
             "from, copied into `--run-dir` (`scripts/run.sh --continue-from OLD_RUN --from-step K` copies it, sets "
             "this to OLD_RUN and `continued_from_step` and `restart_step` to K). On the RESTART of that step the keys whose "
             "`restart` column says \"may change on a continuation\" (the dynamic pressure) may differ from the "
             "checkpoint's (docs/coupling.md section 6, \"Continuation to another dynamic pressure\"); "
             "summary.json records it (`continued_from`). Empty: not a continuation",
             may_change);
    k.integer("continued_from_step", &S::continued_from_step, Range::closed(0, 1e8), "steps",
              "the step K of `continued_from` this run continues from (0: not a continuation); a later restart "
              "of this run from a step after K takes the plain rule (one from K itself is the continuation again)",
              may_change, "[0, restart_step]");
    k.integer("progress_interval", &S::progress_interval, Range::closed(1, 1e8), "steps",
              "progress line in the log (step k of N, percent, elapsed and remaining time, tip amplitude; then "
              "time, TE tip displacement, subiterations, residuals) every this many steps; what `scripts/run.sh` "
              "shows when its output is not a terminal (on a terminal it redraws one line every second)",
              may_change);
    k.boolean("iterations_log", &S::iterations_log,
              "write `iterations.log` (one line per subiteration) in the run folder (a restart appends to it: "
              "it enters the restart hash)");
    k.integer("history_flush_interval", &S::history_flush_interval, Range::closed(1, 1e8), "steps",
              "flush `history.csv` and `iterations.log` every this many steps", may_change);
    // --- handshake
    k.real("node_timeout_s", &S::node_timeout_s, Range::positive(), "s",
           "how long the coupler waits for a node to appear or answer (in `coupled` mode also the wait for INIT, "
           "i.e. the fluid's steady solution: raise it for long steady runs)",
           may_change);
    k.real("liveliness_lease_s", &S::liveliness_lease_s, Range::closed(0.1, 60.0), "s",
           "DDS liveliness lease: a silent node is declared lost after this", may_change);
    return k;
  }();
  return t;
}

CouplerSection read_coupler_section(SectionReader& r) {
  CouplerSection c;
  coupler_keys().read(r, c);
  // Rules between keys.
  if (c.max_subiterations < c.min_subiterations)
    throw ConfigError(r.where("max_subiterations") + ": max_subiterations (" + std::to_string(c.max_subiterations) +
                      ") must be >= min_subiterations (" + std::to_string(c.min_subiterations) + ")");
  if (c.relative_tolerance == 0.0 && c.absolute_tolerance_m == 0.0)
    throw ConfigError(r.where("absolute_tolerance_m") +
                      ": relative_tolerance and absolute_tolerance_m are both 0, so no step could converge; "
                      "give at least one of them a positive value");
  if (c.restart_step > c.steps)
    throw ConfigError(r.where("restart_step") + ": restart_step (" + std::to_string(c.restart_step) +
                      ") is after the last step, steps = " + std::to_string(c.steps) +
                      " (restart from a checkpointed step <= steps; 0 starts afresh)");
  if (c.continued_from.empty() != (c.continued_from_step == 0))
    throw ConfigError(r.where(c.continued_from.empty() ? "continued_from_step" : "continued_from") +
                      ": continued_from and continued_from_step go together (a continuation names the run folder and "
                      "the step it starts from: scripts/run.sh --continue-from OLD_RUN --from-step K sets both)");
  if (c.continued_from_step > 0 && c.restart_step < c.continued_from_step)
    throw ConfigError(r.where("continued_from_step") + ": continued_from_step = " +
                      std::to_string(c.continued_from_step) + " with restart_step = " + std::to_string(c.restart_step) +
                      ": a continued run starts from the checkpoints of that step (restart_step = " +
                      std::to_string(c.continued_from_step) + ") or restarts from a later one of its own");
  if (c.restart_step > 0 && c.mode != "coupled")
    throw ConfigError(r.where("restart_step") + ": restart_step = " + std::to_string(c.restart_step) + " with mode = \"" +
                      c.mode + "\": only a coupled run has checkpoints to restart from (set mode = \"coupled\" or "
                               "restart_step = 0)");
  return c;
}

}  // namespace aero::config
