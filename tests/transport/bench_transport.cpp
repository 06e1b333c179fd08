// Round-trip time of one coupling exchange of baseline size over loopback DDS: the coupler side
// writes a Displacement of 141 x 109 points (translation + rotation, 6 doubles a point) and waits
// for the SurfacePressure (1 double a point) that the fluid side, a separate process, answers.
// Prints the median and the 95th percentile. Run by scripts/bench_transport.sh.
// The two sides are coupler_node and fluid_node on the bus's own topics, so that with
// --security DIR (scripts/make_security.sh DIR --domain D --run-id R) each side runs with that
// node's DDS Security identity and permissions: the cost of authentication and encryption.
//
//   bench_transport [--exchanges N] [--warmup N] [--points N] [--domain D] [--run-id R]
//                   [--dds-profile FILE] [--security DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "idl/transport/coupling.hpp"

using namespace aero::transport;

namespace {

struct Options {
  int exchanges = 1000;
  int warmup = 50;
  std::size_t points = 141 * 109;
  int domain = 200 + static_cast<int>(getpid() % 30);
  std::string run_id = "bench-" + std::to_string(getpid());
  std::string profile;
  std::string security;  ///< a folder of scripts/make_security.sh: DIR/<node>/security.xml
};

SessionOptions session_options(const Options& o, const std::string& node, const std::string& run_id) {
  SessionOptions s;
  s.node = node;
  s.run_id = run_id;
  s.domain = o.domain;
  s.dds_profile = o.profile;
  if (!o.security.empty())
    s.dds_profile = (o.profile.empty() ? default_dds_profile() : o.profile) + "," + o.security + "/" + node + "/security.xml";
  s.config_hash = "bench";
  s.mode = "bench";
  s.lease_s = 3.0;
  return s;
}

/// The fluid side: answers every Displacement with a SurfacePressure of the same step; a
/// Displacement of step -1 ends it.
int echo(const Options& o, const std::string& run_id) {
  Session s(session_options(o, kFluidNode, run_id));
  auto& in = s.reader<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kCouplerNode}});
  auto& out = s.writer<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kCouplerNode}});
  s.announce(false);
  s.await_peers({kCouplerNode}, 30.0);
  s.await_endpoints(30.0);
  s.announce(true);
  SurfacePressure p;
  p.pressure_jump_pa.assign(o.points, 1.0);
  for (;;) {
    std::optional<Displacement> d;
    s.wait_until([&] { return (d = in.take_next()).has_value(); }, 30.0, "a displacement");
    if (d->header.step < 0) return 0;
    p.header = s.header(d->header.step, d->header.subiteration, d->header.time_s);
    p.pressure_jump_pa[0] = d->translation_m[0];
    out.write(p);
  }
}

double quantile(std::vector<double> v, double q) {
  const auto k = static_cast<std::size_t>(std::min<double>(v.size() - 1, q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

int measure(const Options& o, const std::string& run_id) {
  Session s(session_options(o, kCouplerNode, run_id));
  auto& out = s.writer<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kFluidNode}});
  auto& in = s.reader<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kFluidNode}});
  s.announce(false);
  s.await_peers({kFluidNode}, 30.0);
  s.await_endpoints(30.0);
  s.await_peers({kFluidNode}, 30.0, true);
  Displacement d;
  d.translation_m.assign(3 * o.points, 0.0);
  d.rotation_rad.assign(3 * o.points, 0.0);
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(o.exchanges));
  for (int k = 1; k <= o.warmup + o.exchanges; ++k) {
    d.header = s.header(k, 1, 0.0);
    d.translation_m[0] = k;
    const auto t0 = std::chrono::steady_clock::now();
    out.write(d);
    const SurfacePressure p = s.await(in, {k, 1, kFluidNode}, 30.0, "the pressure");
    const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (p.pressure_jump_pa.size() != o.points || p.pressure_jump_pa[0] != k) {
      std::fprintf(stderr, "bench_transport: wrong answer at exchange %d\n", k);
      return 1;
    }
    if (k > o.warmup) ms.push_back(dt);
  }
  d.header = s.header(-1, 0, 0.0);
  out.write(d);
  out.wait_for_acks(5.0);
  const double mb_out = 6.0 * 8.0 * static_cast<double>(o.points) / 1e6, mb_back = 8.0 * static_cast<double>(o.points) / 1e6;
  std::printf("bench_transport: %d exchanges over loopback DDS (%s), domain %d%s\n", o.exchanges,
              s.participant().profile().c_str(), o.domain,
              o.security.empty() ? "" : ", DDS Security (authenticated, encrypted and signed)");
  std::printf("  one exchange: Displacement of %zu points out (%.3f MB), SurfacePressure back (%.3f MB)\n", o.points,
              mb_out, mb_back);
  std::printf("  round trip [ms]: median %.3f   95th percentile %.3f   min %.3f   max %.3f\n", quantile(ms, 0.5),
              quantile(ms, 0.95), *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_transport: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--exchanges") o.exchanges = std::stoi(next());
    else if (a == "--warmup") o.warmup = std::stoi(next());
    else if (a == "--points") o.points = static_cast<std::size_t>(std::stoul(next()));
    else if (a == "--domain") o.domain = std::stoi(next());
    else if (a == "--run-id") o.run_id = next();
    else if (a == "--dds-profile") o.profile = next();
    else if (a == "--security") o.security = next();
    else {
      std::fprintf(stderr,
                   "usage: bench_transport [--exchanges N] [--warmup N] [--points N] [--domain D] [--run-id R] "
                   "[--dds-profile FILE] [--security DIR]\n");
      return 2;
    }
  }
  if (o.exchanges < 1 || o.points < 1) {
    std::fprintf(stderr, "bench_transport: --exchanges and --points must be positive\n");
    return 2;
  }
  const std::string run_id = o.run_id;
  // Fork before any DDS entity exists: the child is the fluid side, in its own process.
  const pid_t child = fork();
  if (child == 0) {
    try {
      _exit(echo(o, run_id));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_transport (fluid side): %s\n", e.what());
      _exit(1);
    }
  }
  int rc = 1;
  try {
    rc = measure(o, run_id);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_transport: %s\n", e.what());
    kill(child, SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return rc != 0 ? rc : (WIFEXITED(status) ? WEXITSTATUS(status) : 1);
}
