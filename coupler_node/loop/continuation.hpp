#pragma once
// A continuation (docs/coupling.md section 6, "Continuation to another dynamic pressure"): a new
// run folder that starts from another run's complete checkpoint set of step K, with the case that
// run ran with and, where it asks for it, another dynamic pressure. scripts/run.sh
// --continue-from OLD_RUN --from-step K --out NEW copies the set (and the restart records,
// history.csv, iterations.log, timing.csv, fluid_history.csv) into NEW and restarts there with
// [coupler] restart_step = continued_from_step = K and continued_from = OLD_RUN, so that the
// plain restart path does the work; the restart hash rule (config::judge_restart_hash) lets the
// keys declared Restart::may_change_on_continuation differ at that start, and nothing else.
#include <string>

#include "common/config/case_config.hpp"
#include "common/config/restart_record.hpp"
#include "common/io/json_file.hpp"

namespace aero::coupler {

/// The dynamic pressure [Pa] the checkpoints a continuation starts from were written with: cfg's
/// when they carry cfg's restart hash (`judged` null), else the value the record of their hash
/// gives (judge_restart_hash's `continued`: case.dynamic_pressure_pa, or case.dynamic_pressure_psi
/// converted), or cfg's when the dynamic pressure is not among the keys that differ.
double continued_dynamic_pressure_pa(const config::CaseConfig& cfg, const config::OtherRestartHash* judged);

/// summary.json's "continued_from": {"run_dir", "step", "dynamic_pressure_pa" (of the checkpoints
/// continued from)}.
io::Json continued_from_json(const config::CaseConfig& cfg, double dynamic_pressure_pa);

/// `coupler_node --check-continuation` (scripts/run.sh --continue-from, before the new run folder
/// is touched): that cfg starts a continuation, that [coupler] continued_from holds the complete
/// checkpoint set of step continued_from_step and the history up to it, and that the set's
/// restart hash is cfg's or differs only in keys a continuation may change. Reads only. Returns
/// the verdict in words; throws config::ConfigError (a bad command line: exit 2) naming each key
/// that differs when the continuation is refused, Failure (input: exit 3) for a damaged file.
std::string check_continuation(const config::CaseConfig& cfg);

}  // namespace aero::coupler
