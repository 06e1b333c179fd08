#include "fluid_node/io/checkpoint.hpp"

#include <cmath>
#include <cstdint>

#include "common/io/record_file.hpp"

namespace aero::fluid::io {

namespace {

const char* kind_name(StateFile k) { return k == StateFile::checkpoint ? "fluid_checkpoint" : "fluid_steady_flow"; }

const char* remedy(StateFile k) {
  return k == StateFile::checkpoint
             ? "restart from another checkpoint step, or run the case afresh"
             : "give the steady_flow.bin of an earlier run of this grid, or leave [fluid] steady_start_file empty "
               "to compute the steady flow again";
}

std::size_t points(const std::array<int, 3>& n) {
  return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
}

}  // namespace

void write_checkpoint(const std::string& path, const std::array<int, 3>& n, const CommittedState& s,
                      const CheckpointInfo& info, StateFile kind) {
  const std::size_t np = points(n);
  if (s.un.size() != 5 * np || s.unm1.size() != 5 * np || s.xn.size() != 3 * np || s.xnm1.size() != 3 * np)
    throw std::invalid_argument("fluid checkpoint: the state does not match the grid size");
  ::aero::io::RecordWriter w(path, kind_name(kind));
  w.put("ni", std::int64_t{n[0]});
  w.put("nj", std::int64_t{n[1]});
  w.put("nk", std::int64_t{n[2]});
  w.put("step", static_cast<std::int64_t>(s.step));
  w.put("have_previous", std::int64_t{s.have_previous ? 1 : 0});
  w.put("time", s.time);
  w.put("dt", s.dt);
  w.put("mach", info.mach);
  w.put("alpha_deg", info.alpha_deg);
  w.put_text("config_hash", info.config_hash);
  w.put_text("steady_flow_hash", info.steady_flow_hash);
  w.put_array("U_n", s.un);
  w.put_array("U_nm1", s.unm1);
  w.put_array("x_n", s.xn);
  w.put_array("x_nm1", s.xnm1);
  w.commit();
}

CommittedState read_checkpoint(const std::string& path, const std::array<int, 3>& n, CheckpointInfo* info,
                               StateFile kind) {
  const auto f = ::aero::io::RecordFile::read(path, kind_name(kind), remedy(kind));
  const std::array<long long, 3> m{f.integer("ni"), f.integer("nj"), f.integer("nk")};
  if (m[0] != n[0] || m[1] != n[1] || m[2] != n[2])
    f.fail("written for a " + std::to_string(m[0]) + " x " + std::to_string(m[1]) + " x " + std::to_string(m[2]) +
           " grid, the case has " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]));
  const std::size_t np = points(n);
  CommittedState s;
  s.step = f.integer("step");
  s.have_previous = f.integer("have_previous") != 0;
  s.time = f.real("time");
  s.dt = f.real("dt");
  // What the checksum cannot tell: values no run of this tool writes (a file edited and resealed).
  if (s.step < 0) f.fail("step " + std::to_string(s.step) + " is negative");
  if (!std::isfinite(s.time)) f.fail("its time is not a finite number");
  if (!std::isfinite(s.dt) || s.dt < 0.0) f.fail("its time step is not a finite number >= 0");
  s.un = f.reals("U_n", static_cast<long long>(5 * np));
  s.unm1 = f.reals("U_nm1", static_cast<long long>(5 * np));
  s.xn = f.reals("x_n", static_cast<long long>(3 * np));
  s.xnm1 = f.reals("x_nm1", static_cast<long long>(3 * np));
  if (info) {
    info->mach = f.real("mach");
    info->alpha_deg = f.real("alpha_deg");
    info->config_hash = f.text("config_hash");
    info->steady_flow_hash = f.text("steady_flow_hash");
  }
  return s;
}

}  // namespace aero::fluid::io
