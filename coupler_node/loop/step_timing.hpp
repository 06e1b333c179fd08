#pragma once
// Where the wall time of each step of a coupled run goes (docs/performance.md): what the coupler
// measures itself (the round trip of every exchange, the mapping, the time between two committed
// steps) joined with what each node reports of its own time in its timing record
// (common/timing/timing_record.hpp), one row per step.
//
// The scheme is sequential (fluid, then structure, then the coupler's update), so the items of
// the critical path add up to the step's wall time:
//   fluid_flow_s               the fluid's Newton-like subiterations             (record flow_s)
//   fluid_grid_s               grid motion and metrics                            (grid_s)
//   fluid_other_s              the rest of the fluid's work of a subiteration     (work_s - flow_s - grid_s)
//   structure_assembly_s       residual and tangent assembly of Newton            (assembly_s)
//   structure_factorization_s  numeric factorizations of the tangent             (factorization_s)
//   structure_solve_s          triangular solves                                  (solve_s)
//   structure_other_s          the rest of the structure's work (Newmark update, nodal motion)
//   commit_s                   the nodes' COMMIT and CHECKPOINT work (both work at once: the longer)
//   mapping_s                  the two consistent mappings, measured by the coupling loop
//   transport_s                every round trip less the node work inside it: serialisation,
//                              DDS delivery both ways, the node's wake-up and its own bookkeeping
//   coupler_s                  the rest of the step's wall time: acceleration, convergence test,
//                              history and timing lines, copies into and out of the samples
// and, overlapping them (each node's idle time, not part of the sum):
//   fluid_wait_s, structure_wait_s   time the node waited for a command and its data
// A node that sends no record (e.g. the tests' stand-ins) has its whole round trip counted as its
// "other" work: its time is then not split into work and transport.
// The time of a step runs from the previous step's history line to its own, so a checkpoint of
// step n (written after the history line of n) counts in the row of step n + 1.
#include <optional>
#include <string>
#include <vector>

#include "common/timing/timing_record.hpp"

namespace aero::coupler {

struct StepTimingRow {
  int step = 0;
  double wall_s = 0.0;
  double fluid_flow_s = 0.0, fluid_grid_s = 0.0, fluid_other_s = 0.0;
  double structure_assembly_s = 0.0, structure_factorization_s = 0.0, structure_solve_s = 0.0,
         structure_other_s = 0.0;
  double commit_s = 0.0, mapping_s = 0.0, transport_s = 0.0, coupler_s = 0.0;
  double fluid_wait_s = 0.0, structure_wait_s = 0.0;
  int subiterations = 0;
  int newton_iterations = 0;  ///< the structure's, summed over the step's subiterations
  int factorizations = 0;     ///< the structure's numeric factorizations in the step

  /// Adds every figure of `o` (not the step number).
  void accumulate(const StepTimingRow& o);
};

/// One row's figure by its column name, for tables and files: the names of columns() in order.
struct TimingColumn {
  const char* name;    ///< column of timing.csv
  const char* label;   ///< row of the printed table
  bool critical_path;  ///< part of the sum that makes wall_s
  double StepTimingRow::*seconds;
};
/// The timed columns of timing.csv after step and wall_s (counts follow them).
const std::vector<TimingColumn>& timing_columns();

class StepTimingLog {
 public:
  /// `start`: the origin of the first step's wall time (just before the first step runs).
  explicit StepTimingLog(timing::Clock::time_point start = timing::Clock::now()) : last_close_(start) {}

  /// A fluid subiteration: the round trip the coupler saw [s] and the fluid's record.
  void fluid_exchange(double round_trip_s, const std::optional<timing::StageTimes>& record);
  /// A structure subiteration: round trip [s], record and the Newton iterations it reported.
  void structure_exchange(double round_trip_s, const std::optional<timing::StageTimes>& record,
                          int newton_iterations);
  /// COMMIT or CHECKPOINT to both nodes: round trip [s] and both records.
  void both_exchange(double round_trip_s, const std::optional<timing::StageTimes>& fluid,
                     const std::optional<timing::StageTimes>& structure);
  /// Ends the row of `step` (its history line is being written): wall time since the previous
  /// close (or the start), the loop's mapping time; the coupler's share is what is left.
  StepTimingRow close_step(int step, int subiterations, double mapping_s);

  /// Sum of the closed rows after the first (the first step of a launch carries start-up costs:
  /// first touches of memory, DDS discovery of the data writers); all rows when only one closed.
  [[nodiscard]] StepTimingRow totals() const;
  /// How many rows totals() adds up.
  [[nodiscard]] int steps_in_totals() const;

 private:
  timing::Clock::time_point last_close_;
  StepTimingRow open_;  ///< the row being filled
  StepTimingRow first_, rest_;
  int closed_ = 0;
};

/// The breakdown as a text table, one line per item: label, ms per step, % of the step; then
/// the waits and the counts per step and per subiteration. `rows` is the number of steps in
/// `sum` (its figures are sums over them).
std::string timing_table(const StepTimingRow& sum, int rows);

}  // namespace aero::coupler
