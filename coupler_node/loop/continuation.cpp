#include "coupler_node/loop/continuation.hpp"

#include <filesystem>

#include "common/config/config_error.hpp"
#include "common/units.hpp"
#include "coupler_node/loop/coupler_checkpoint.hpp"
#include "coupler_node/loop/run_outputs.hpp"

namespace aero::coupler {

double continued_dynamic_pressure_pa(const config::CaseConfig& cfg, const config::OtherRestartHash* judged) {
  if (judged)
    for (const config::KeyChange& c : judged->continued) {
      if (c.then.empty()) continue;
      if (c.key == "case.dynamic_pressure_pa") return std::stod(c.then);
      if (c.key == "case.dynamic_pressure_psi") return units::pa_per_psi * std::stod(c.then);
    }
  return cfg.case_.dynamic_pressure_pa;
}

io::Json continued_from_json(const config::CaseConfig& cfg, double dynamic_pressure_pa) {
  io::Json j = io::Json::object();
  j["run_dir"] = cfg.coupler.continued_from;
  j["step"] = cfg.coupler.continued_from_step;
  j["dynamic_pressure_pa"] = dynamic_pressure_pa;
  return j;
}

std::string check_continuation(const config::CaseConfig& cfg) {
  const auto& k = cfg.coupler;
  if (!config::is_continuation_start(cfg))
    throw config::ConfigError(
        "--check-continuation: the case does not start a continuation (it needs [coupler] continued_from, "
        "continued_from_step = K and restart_step = K; scripts/run.sh --continue-from OLD_RUN --from-step K sets them)");
  const std::string& old = k.continued_from;
  const int step = k.continued_from_step;
  if (k.steps <= step)
    throw config::ConfigError("[coupler] steps = " + std::to_string(k.steps) + ": a continuation from step " +
                              std::to_string(step) + " needs more steps to run (e.g. --set coupler.steps=" +
                              std::to_string(2 * step) + ")");
  std::error_code ec;
  if (!std::filesystem::is_directory(old, ec))
    throw config::ConfigError("[coupler] continued_from '" + old + "': not a folder (give the run folder of an earlier run)");
  // Present, complete, checksums and step of every file of the set, and history.csv up to K.
  check_checkpoint_set(old, {"fluid_node", "structure_node", "coupler_node"}, step);
  RunOutputs::check_restart(old, step);
  const std::string path = checkpoint_path(old, "coupler_node", step);
  const std::string written = coupler_checkpoint_hash(path);
  const std::string what = "the continuation of " + old + " from step " + std::to_string(step);
  if (written == cfg.restart_hash_hex())
    return what + " is accepted: its checkpoints have this run's restart hash " + written +
           " (no key that enters it differs)";
  const config::OtherRestartHash j = config::judge_restart_hash(cfg, old, written);
  if (!j.accepted)
    throw config::ConfigError(what + " is refused: " + path + " was written with restart hash " + written +
                              ", this run has " + cfg.restart_hash_hex() + ": " + j.why +
                              ". A continuation may change only the keys docs/configuration.md marks \"may change\" or "
                              "\"may change on a continuation\" (the dynamic pressure: --q-psi Q, or --set "
                              "case.dynamic_pressure_pa=...)");
  return what + " is accepted: " + j.why;
}

}  // namespace aero::coupler
