#include "coupler_node/loop/step_timing.hpp"

#include <algorithm>
#include <cstdio>

namespace aero::coupler {

const std::vector<TimingColumn>& timing_columns() {
  static const std::vector<TimingColumn> columns = {
      {"fluid_flow_s", "fluid subiterations", true, &StepTimingRow::fluid_flow_s},
      {"fluid_grid_s", "fluid grid motion and metrics", true, &StepTimingRow::fluid_grid_s},
      {"fluid_other_s", "fluid other (pressure, copies)", true, &StepTimingRow::fluid_other_s},
      {"structure_assembly_s", "structure Newton: assembly", true, &StepTimingRow::structure_assembly_s},
      {"structure_factorization_s", "structure Newton: factorization", true,
       &StepTimingRow::structure_factorization_s},
      {"structure_solve_s", "structure Newton: solves", true, &StepTimingRow::structure_solve_s},
      {"structure_other_s", "structure other (Newmark, motion)", true, &StepTimingRow::structure_other_s},
      {"commit_s", "commit and checkpoints (nodes)", true, &StepTimingRow::commit_s},
      {"mapping_s", "mapping", true, &StepTimingRow::mapping_s},
      {"transport_s", "DDS transport", true, &StepTimingRow::transport_s},
      {"coupler_s", "coupler", true, &StepTimingRow::coupler_s},
      {"fluid_wait_s", "fluid waiting", false, &StepTimingRow::fluid_wait_s},
      {"structure_wait_s", "structure waiting", false, &StepTimingRow::structure_wait_s},
  };
  return columns;
}

void StepTimingRow::accumulate(const StepTimingRow& o) {
  wall_s += o.wall_s;
  for (const TimingColumn& c : timing_columns()) this->*c.seconds += o.*c.seconds;
  subiterations += o.subiterations;
  newton_iterations += o.newton_iterations;
  factorizations += o.factorizations;
}

namespace {
/// The node's work inside a round trip, and the transport share of it.
double work_of(const std::optional<timing::StageTimes>& r, double round_trip_s) {
  return r ? std::clamp(r->get("work_s"), 0.0, round_trip_s) : round_trip_s;
}
}  // namespace

void StepTimingLog::fluid_exchange(double round_trip_s, const std::optional<timing::StageTimes>& r) {
  const double work = work_of(r, round_trip_s);
  open_.transport_s += round_trip_s - work;
  if (!r) {
    open_.fluid_other_s += work;
    return;
  }
  const double flow = std::min(r->get("flow_s"), work);
  const double grid = std::min(r->get("grid_s"), work - flow);
  open_.fluid_flow_s += flow;
  open_.fluid_grid_s += grid;
  open_.fluid_other_s += work - flow - grid;
  open_.fluid_wait_s += r->get("wait_s");
}

void StepTimingLog::structure_exchange(double round_trip_s, const std::optional<timing::StageTimes>& r,
                                       int newton_iterations) {
  const double work = work_of(r, round_trip_s);
  open_.transport_s += round_trip_s - work;
  open_.newton_iterations += newton_iterations;
  if (!r) {
    open_.structure_other_s += work;
    return;
  }
  double left = work;
  const auto take = [&](const char* key) {
    const double v = std::min(r->get(key), left);
    left -= v;
    return v;
  };
  open_.structure_assembly_s += take("assembly_s");
  open_.structure_factorization_s += take("factorization_s");
  open_.structure_solve_s += take("solve_s");
  open_.structure_other_s += left;
  open_.factorizations += static_cast<int>(r->get("factorizations"));
  open_.structure_wait_s += r->get("wait_s");
}

void StepTimingLog::both_exchange(double round_trip_s, const std::optional<timing::StageTimes>& fluid,
                                  const std::optional<timing::StageTimes>& structure) {
  const double work = std::max(work_of(fluid, round_trip_s), work_of(structure, round_trip_s));
  open_.commit_s += work;
  open_.transport_s += round_trip_s - work;
  if (fluid) open_.fluid_wait_s += fluid->get("wait_s");
  if (structure) open_.structure_wait_s += structure->get("wait_s");
}

StepTimingRow StepTimingLog::close_step(int step, int subiterations, double mapping_s) {
  const timing::Clock::time_point now = timing::Clock::now();
  StepTimingRow row = open_;
  row.step = step;
  row.subiterations = subiterations;
  row.wall_s = std::chrono::duration<double>(now - last_close_).count();
  row.mapping_s = mapping_s;
  double path = 0.0;
  for (const TimingColumn& c : timing_columns())
    if (c.critical_path && c.seconds != &StepTimingRow::coupler_s) path += row.*c.seconds;
  row.coupler_s = std::max(0.0, row.wall_s - path);
  last_close_ = now;
  open_ = StepTimingRow{};
  (closed_ == 0 ? first_ : rest_).accumulate(row);
  ++closed_;
  return row;
}

StepTimingRow StepTimingLog::totals() const { return closed_ > 1 ? rest_ : first_; }

int StepTimingLog::steps_in_totals() const { return closed_ > 1 ? closed_ - 1 : closed_; }

std::string timing_table(const StepTimingRow& sum, int rows) {
  const double n = std::max(rows, 1);
  const double wall = sum.wall_s / n;
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-36s %11s %7s\n", "per step", "ms", "%");
  out += line;
  for (const TimingColumn& c : timing_columns()) {
    const double v = sum.*c.seconds / n;
    std::snprintf(line, sizeof line, "%-36s %11.3f %7.2f%s\n", c.label, 1e3 * v, wall > 0.0 ? 100.0 * v / wall : 0.0,
                  c.critical_path ? "" : "  (overlaps the rows above)");
    out += line;
  }
  std::snprintf(line, sizeof line, "%-36s %11.3f %7.2f\n", "step (wall)", 1e3 * wall, 100.0);
  out += line;
  const double subs = std::max(sum.subiterations, 1);
  std::snprintf(line, sizeof line,
                "%d steps; per step: %.2f subiterations, %.2f Newton iterations, %.2f factorizations; "
                "per subiteration: %.2f Newton iterations, %.2f factorizations\n",
                rows, sum.subiterations / n, sum.newton_iterations / n, sum.factorizations / n,
                sum.newton_iterations / subs, sum.factorizations / subs);
  out += line;
  return out;
}

}  // namespace aero::coupler
