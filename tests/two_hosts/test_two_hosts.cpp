// scripts/run_two_hosts.sh (two network namespaces, a veth pair, unicast DDS profiles from
// configs/dds/two_hosts.xml.template) against scripts/run.sh (one host, loopback):
//  - the transport check (the protocol at full size, every value checked on both sides) passes
//    across the two namespaces, the profiles name only the veth addresses with multicast off, and
//    the namespaces are gone afterwards;
//  - a coupled run gives the same history.csv on two hosts as on one, byte for byte (reference:
//    the one-host run; the numerics do not depend on the transport): with the analytic stand-ins
//    of tests/coupler_bus (NOT solvers) behind the node names, and with the real nodes on a
//    short coarse case.
//  - with the fluid node on 2 MPI ranks, one on each host (run_two_hosts.sh --fluid-ranks 2: Open
//    MPI over the veth pair, its daemon on host B started through a launch agent), the same
//    history.csv, fluid_history.csv and flow .pvts pieces as with 2 ranks on one host, byte for
//    byte (the same decomposition and arithmetic; only the transport differs);
//  - with the "secure" profile (run_two_hosts.sh --secure: DDS Security, scripts/make_security.sh)
//    the coupled stand-in run gives the same history.csv as the plain run, and a capture of host
//    A's veth (tcpdump) holds the bytes of known pressure values (the transport check's, exact
//    doubles) in the plain run and none of them in the secure run.
// Skipped (with the reason) only for what the machine lacks: not root, no network namespaces, and
// for the secure ones openssl, the Cyclone security plugins or tcpdump (the scripts exit 77 before
// any node starts). A node that fails, or an exit 77 once the nodes ran, fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "tests/integration/process.hpp"
#include "idl/support/transport_check.hpp"

using aero::test::Process;
namespace fs = std::filesystem;

namespace {

constexpr int kSkipped = 77;  // run_two_hosts.sh, make_security.sh: a missing capability of the machine

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_two_hosts_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

struct ScriptRun {
  int code = -1;
  std::string output;
  pid_t pid = -1;
};

ScriptRun run_script(const std::string& script, const fs::path& out, std::vector<std::string> args, double timeout_s,
                     const std::string& bin = AERO_BIN_DIR) {
  ::setenv("AEROELASTIC_BIN", bin.c_str(), 1);
  args.insert(args.begin(), {"--out", out.string(), "--no-postprocess"});
  const fs::path log = out.string() + ".terminal.log";
  Process p(
      "/bin/bash", [&] {
        std::vector<std::string> a = {std::string(AERO_SOURCE_DIR) + "/scripts/" + script};
        a.insert(a.end(), args.begin(), args.end());
        return a;
      }(),
      log.string());
  ScriptRun r;
  r.pid = p.pid();
  r.code = p.wait(timeout_s);
  r.output = p.log();
  fs::remove(log);
  return r;
}

/// True when `r` is run_two_hosts.sh's exit for a missing capability: 77, given before any node
/// was started (no node log in `out`). An exit 77 after the nodes ran is a failure of the code.
bool machine_lacks_capability(const ScriptRun& r, const fs::path& out) {
  if (r.code != kSkipped) return false;
  for (const char* n : {"fluid_node.log", "structure_node.log", "coupler_node.log"}) {
    EXPECT_FALSE(fs::exists(out / n)) << "exit 77 after " << n << " was written: not a missing capability:\n"
                                      << r.output;
    if (fs::exists(out / n)) return false;
  }
  return true;
}

void skip_unless_namespaces() {
  if (::geteuid() != 0) GTEST_SKIP() << "not root: run_two_hosts.sh needs root for ip netns (CI runs as root)";
  if (std::system("ip netns list > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "`ip netns` is not available here (iproute2 missing or no network namespaces)";
}

/// A bin folder with the stand-ins behind the fluid_node / structure_node names.
fs::path standin_bin() {
  const fs::path d = fs::temp_directory_path() / ("aero_two_hosts_bin_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  fs::create_symlink(AERO_COUPLER_NODE, d / "coupler_node");
  fs::create_symlink(fs::path(AERO_COUPLER_NODE).parent_path() / "run_summary", d / "run_summary");
  for (const auto& [name, args] : {std::pair<std::string, std::string>{"fluid_node", "--role fluid"},
                                   {"structure_node", "--role structure --memory 0.5"}}) {
    std::ofstream f(d / name);
    f << "#!/bin/sh\nexec " << AERO_STANDIN << " " << args << " \"$@\"\n";
    f.close();
    fs::permissions(d / name, fs::perms::owner_all);
  }
  return d;
}

}  // namespace

TEST(TwoHosts, CoupledStandInsGiveTheSameHistoryOnTwoHostsAsOnOne) {
  skip_unless_namespaces();
  const fs::path bin = standin_bin();
  const std::vector<std::string> sets = {"--set", "coupler.mode=\"coupled\"", "--set", "coupler.steps=30",
                                         "--set", "coupler.dt_s=1.0e-3", "--set", "coupler.max_subiterations=30"};
  const fs::path one = fresh_dir("standins_one"), two = fresh_dir("standins_two");
  const ScriptRun a = run_script("run.sh", one, sets, 120.0, bin.string());
  ASSERT_EQ(a.code, 0) << a.output;
  const ScriptRun b = run_script("run_two_hosts.sh", two, sets, 120.0, bin.string());
  if (machine_lacks_capability(b, two)) GTEST_SKIP() << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_NE(b.output.find("veth pair (host A end): "), std::string::npos) << b.output;
  const std::string h1 = slurp(one / "history.csv"), h2 = slurp(two / "history.csv");
  EXPECT_EQ(std::count(h1.begin(), h1.end(), '\n'), 31);
  EXPECT_EQ(h1, h2) << "one host:\n"
                    << h1 << "two hosts:\n"
                    << h2;
  EXPECT_EQ(slurp(one / "iterations.log"), slurp(two / "iterations.log"));
  fs::remove_all(bin);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(one);
    fs::remove_all(two);
  }
}

TEST(TwoHosts, TransportCheckPassesAcrossTwoNamespacesOverUnicastOnTheVethPair) {
  skip_unless_namespaces();
  const fs::path out = fresh_dir("transport");
  const ScriptRun r = run_script("run_two_hosts.sh", out,
                                 {"--set", "coupler.mode=\"transport-check\"", "--set", "coupler.steps=20", "--set",
                                  "coupler.max_subiterations=3"},
                                 240.0);
  if (machine_lacks_capability(r, out)) GTEST_SKIP() << r.output;
  ASSERT_EQ(r.code, 0) << r.output << "\n"
                       << slurp(out / "coupler_node.log");
  EXPECT_NE(r.output.find("host A = namespace aero-a-" + std::to_string(r.pid) + " (10.201.0.1): fluid_node"),
            std::string::npos)
      << r.output;
  const std::string coupler = slurp(out / "coupler_node.log");
  EXPECT_NE(coupler.find("transport check passed: 60 exchanges"), std::string::npos) << coupler;
  // It says that it computed no physics: summary.json and the launcher's last line.
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"verdict\": \"transport check: no physics computed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  const auto last = r.output.find_last_not_of('\n');
  const std::string final_line = r.output.substr(r.output.rfind('\n', last) + 1);
  EXPECT_EQ(final_line.rfind("run_two_hosts.sh: transport check: no physics computed", 0), 0u) << r.output;
  // Each node ran with its host's profile; the profiles name only the two veth addresses.
  EXPECT_NE(slurp(out / "fluid_node.log").find("dds-host-a.xml"), std::string::npos) << slurp(out / "fluid_node.log");
  EXPECT_NE(coupler.find("dds-host-b.xml"), std::string::npos) << coupler;
  for (const char* f : {"dds-host-a.xml", "dds-host-b.xml"}) {
    const std::string x = slurp(out / f);
    EXPECT_NE(x.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos) << f;
    EXPECT_EQ(x.find("127.0.0.1"), std::string::npos) << f;
    EXPECT_EQ(x.find("@"), std::string::npos) << f << ": a placeholder left";
    EXPECT_NE(x.find("<NetworkInterface address=\"10.201.0."), std::string::npos) << f;
  }
  // Nothing left behind: no namespace, no veth.
  const std::string ns = command_output("ip netns list");
  EXPECT_EQ(ns.find("aero-a-" + std::to_string(r.pid)), std::string::npos) << ns;
  EXPECT_EQ(ns.find("aero-b-" + std::to_string(r.pid)), std::string::npos) << ns;
  EXPECT_EQ(command_output("ip link show").find("aeroa" + std::to_string(r.pid)), std::string::npos);
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(TwoHosts, CoupledRunGivesTheSameHistoryOnTwoHostsAsOnOne) {
  skip_unless_namespaces();
  // A few steps of the real coupled case on the coarse grid, the wing released with 0.5 m/s in
  // its first bending mode (short steady start: the comparison needs the same numbers, not a
  // converged flow).
  const std::vector<std::string> sets = {"--set", "coupler.mode=\"coupled\"", "--set", "coupler.steps=4",
                                         "--set", "coupler.max_subiterations=4", "--set",
                                         "fluid.steady_max_iterations=30", "--set",
                                         "structure.initial_condition=\"first_bending_mode\"", "--set",
                                         "structure.initial_velocity_m_s=0.5"};
  const fs::path one = fresh_dir("coupled_one"), two = fresh_dir("coupled_two");
  const ScriptRun a = run_script("run.sh", one, sets, 280.0);
  ASSERT_EQ(a.code, 0) << a.output;
  // Both physics nodes ran the coupled mode (they log "bus mode 'coupled'", idl/support/bus_setup.cpp).
  for (const char* n : {"fluid_node.log", "structure_node.log"})
    EXPECT_NE(slurp(one / n).find("bus mode 'coupled'"), std::string::npos) << n << ":\n"
                                                                            << slurp(one / n);
  const ScriptRun b = run_script("run_two_hosts.sh", two, sets, 280.0);
  if (machine_lacks_capability(b, two)) GTEST_SKIP() << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string h1 = slurp(one / "history.csv"), h2 = slurp(two / "history.csv");
  EXPECT_FALSE(h1.empty());
  EXPECT_EQ(h1, h2) << "one host:\n"
                    << h1 << "two hosts:\n"
                    << h2;
  EXPECT_EQ(slurp(one / "iterations.log"), slurp(two / "iterations.log"));
  std::printf("one host and two hosts: history.csv of %zu bytes, identical: %s\n", h1.size(), h1 == h2 ? "yes" : "no");
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(one);
    fs::remove_all(two);
  }
}

TEST(TwoHosts, FluidRanksAcrossBothHostsGiveTheOneHostHistory) {
  skip_unless_namespaces();
  if (std::system("command -v mpirun > /dev/null 2>&1 && command -v unshare > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "mpirun (openmpi-bin) or unshare (util-linux) is not installed";
  // The coupled run of CoupledRunGivesTheSameHistoryOnTwoHostsAsOnOne with the fluid node on 2
  // MPI ranks: on one host (scripts/run.sh --fluid-ranks 2: shared memory) and with one rank on
  // each host (run_two_hosts.sh --fluid-ranks 2: Open MPI's TCP transport over the veth pair,
  // its daemon on host B started through the launch agent). The same decomposition and the same
  // arithmetic (a reduction over 2 ranks is one addition, the same in either order), only the
  // transport differs: the histories must be the same byte for byte; the fluid's forces too.
  const std::vector<std::string> sets = {"--fluid-ranks", "2", "--set", "coupler.mode=\"coupled\"", "--set",
                                         "coupler.steps=4", "--set", "coupler.max_subiterations=4", "--set",
                                         "fluid.steady_max_iterations=30", "--set",
                                         "structure.initial_condition=\"first_bending_mode\"", "--set",
                                         "structure.initial_velocity_m_s=0.5", "--set", "fluid.vtk_interval=4"};
  const fs::path one = fresh_dir("ranks_one"), two = fresh_dir("ranks_two");
  const ScriptRun a = run_script("run.sh", one, sets, 400.0);
  ASSERT_EQ(a.code, 0) << a.output << "\n"
                       << slurp(one / "fluid_node.log");
  const ScriptRun b = run_script("run_two_hosts.sh", two, sets, 400.0);
  if (machine_lacks_capability(b, two)) GTEST_SKIP() << b.output;
  ASSERT_EQ(b.code, 0) << b.output << "\n"
                       << slurp(two / "fluid_node.log");
  EXPECT_NE(b.output.find("fluid_node on 2 MPI ranks: 1 on host A, 1 on host B"), std::string::npos) << b.output;
  // Open MPI started its daemon on host B through the agent, and mapped rank 1 there.
  const std::string agent = slurp(two / "mpi-agent.log");
  EXPECT_NE(agent.find("Open MPI daemon for host 10.201.0.2 in namespace aero-b-" + std::to_string(b.pid)), std::string::npos)
      << agent;
  const std::string fluid = slurp(two / "fluid_node.log");
  EXPECT_NE(fluid.find("2 MPI ranks, decomposition"), std::string::npos) << fluid;
  const auto map_b = fluid.find("Data for node: 10.201.0.2");
  ASSERT_NE(map_b, std::string::npos) << fluid;
  EXPECT_NE(fluid.find("Process rank: 1", map_b), std::string::npos) << fluid;
  // The halo exchanges crossed the veth pair: rank 1 sends rank 0 its 3 layers of 31 x 45 nodes
  // x 5 doubles (the 2x1x1 cut of the coarse grid) at every update, at least in each of the 30
  // steady iterations: 30 x 167,400 bytes = 5.0 MB received on host A at the least.
  const auto at = b.output.find("veth pair (host A end): ");
  ASSERT_NE(at, std::string::npos) << b.output;
  const long long received = std::stoll(b.output.substr(at + 24));
  EXPECT_GT(received, 30LL * 3 * 31 * 45 * 5 * 8) << b.output;
  for (const char* f : {"history.csv", "iterations.log", "fluid_history.csv"})
    EXPECT_EQ(slurp(one / f), slurp(two / f)) << f << " differs between one host and two";
  // The flow output: the .pvts and both pieces (rank 1's written on host B into the shared folder).
  for (const char* f : {"flow_step_000004.pvts", "flow_step_000004_0.vts", "flow_step_000004_1.vts"})
    EXPECT_EQ(slurp(one / f), slurp(two / f)) << f;
  std::printf("fluid on 2 ranks, one host and one rank on each of two hosts: history.csv of %zu bytes identical: %s; %lld bytes received on host A's veth\n",
              slurp(one / "history.csv").size(), slurp(one / "history.csv") == slurp(two / "history.csv") ? "yes" : "no",
              received);
  const std::string ns = command_output("ip netns list");
  EXPECT_EQ(ns.find("aero-b-" + std::to_string(b.pid)), std::string::npos) << ns;
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(one);
    fs::remove_all(two);
  }
}

namespace {

const std::vector<std::string> kStandInSets = {"--set", "coupler.mode=\"coupled\"", "--set", "coupler.steps=30",
                                               "--set", "coupler.dt_s=1.0e-3", "--set", "coupler.max_subiterations=30"};

/// How many of the known pressure values (transport check: exact doubles of every exchange of
/// steps 1..`steps`, subiterations 1..`subs`, every 37th of `n` points) appear, as their 8 bytes,
/// in `pcap`; `total` gets how many were looked for.
std::size_t pressures_in_clear(const std::string& pcap, int steps, int subs, std::size_t n, std::size_t& total) {
  std::size_t found = 0;
  total = 0;
  for (int step = 1; step <= steps; step += 4)
    for (int sub = 1; sub <= subs; ++sub)
      for (std::size_t k = 0; k < n; k += 37) {
        const double v = aero::bus::check::value(aero::bus::check::Field::pressure_jump, step, sub, k);
        char bytes[sizeof v];
        std::memcpy(bytes, &v, sizeof v);  // the wire's little-endian CDR is the host's layout here
        ++total;
        if (pcap.find(std::string(bytes, sizeof v)) != std::string::npos) ++found;
      }
  return found;
}

}  // namespace

TEST(TwoHosts, SecureProfileGivesTheSameHistoryAsThePlainOne) {
  skip_unless_namespaces();
  const fs::path bin = standin_bin();
  const fs::path plain = fresh_dir("plain"), secure = fresh_dir("secure");
  const ScriptRun a = run_script("run_two_hosts.sh", plain, kStandInSets, 120.0, bin.string());
  if (machine_lacks_capability(a, plain)) GTEST_SKIP() << a.output;
  ASSERT_EQ(a.code, 0) << a.output;
  std::vector<std::string> secure_args = {"--secure"};
  secure_args.insert(secure_args.end(), kStandInSets.begin(), kStandInSets.end());
  const ScriptRun b = run_script("run_two_hosts.sh", secure, secure_args, 180.0, bin.string());
  if (machine_lacks_capability(b, secure)) GTEST_SKIP() << b.output;
  ASSERT_EQ(b.code, 0) << b.output << "\n"
                       << slurp(secure / "coupler_node.log");
  EXPECT_NE(b.output.find("secure profile: DDS Security"), std::string::npos) << b.output;
  // Each node ran with its host's profile and its own identity.
  for (const char* n : {"fluid_node", "structure_node", "coupler_node"})
    EXPECT_NE(slurp(secure / (std::string(n) + ".log")).find("security/" + std::string(n) + "/security.xml"),
              std::string::npos)
        << n;
  const std::string h1 = slurp(plain / "history.csv"), h2 = slurp(secure / "history.csv");
  EXPECT_EQ(std::count(h1.begin(), h1.end(), '\n'), 31);
  EXPECT_EQ(h1, h2) << "plain:\n"
                    << h1 << "secure:\n"
                    << h2;
  EXPECT_EQ(slurp(plain / "iterations.log"), slurp(secure / "iterations.log"));
  std::printf("two hosts, plain and secure: history.csv of %zu bytes, identical: %s\n", h1.size(), h1 == h2 ? "yes" : "no");
  fs::remove_all(bin);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(plain);
    fs::remove_all(secure);
  }
}

TEST(TwoHosts, SecurePayloadIsNotInClearOnTheVethWhileThePlainOneIs) {
  skip_unless_namespaces();
  const int steps = 20, subs = 3;
  const std::vector<std::string> sets = {"--capture", "--set", "coupler.mode=\"transport-check\"", "--set",
                                         "coupler.steps=" + std::to_string(steps), "--set",
                                         "coupler.max_subiterations=" + std::to_string(subs)};
  std::size_t found[2] = {0, 0}, total = 0, bytes[2] = {0, 0};
  for (int secure = 0; secure < 2; ++secure) {
    const fs::path out = fresh_dir(secure ? "capture_secure" : "capture_plain");
    std::vector<std::string> args = sets;
    if (secure) args.insert(args.begin(), "--secure");
    const ScriptRun r = run_script("run_two_hosts.sh", out, args, 180.0);
    if (machine_lacks_capability(r, out)) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string coupler = slurp(out / "coupler_node.log");
    ASSERT_NE(coupler.find("transport check passed: 60 exchanges"), std::string::npos) << coupler;
    const auto at = coupler.find("fluid mesh ");
    ASSERT_NE(at, std::string::npos) << coupler;
    const std::size_t n = std::stoul(coupler.substr(at + 11));
    const std::string pcap = slurp(out / "veth-host-a.pcap");
    bytes[secure] = pcap.size();
    ASSERT_GT(pcap.size(), 100000u) << "the capture is (nearly) empty:\n"
                                    << slurp(out / "tcpdump.log");
    found[secure] = pressures_in_clear(pcap, steps, subs, n, total);
    if (!::testing::Test::HasFailure()) fs::remove_all(out);
  }
  // Plain: the doubles travel as they are (a few may straddle two UDP fragments).
  EXPECT_GE(found[0], total * 9 / 10) << found[0] << " of " << total << " known pressure values in the plain capture";
  EXPECT_EQ(found[1], 0u) << found[1] << " of " << total << " known pressure values in clear in the secure capture";
  std::printf("veth capture of host A: plain %zu bytes, %zu of %zu known pressure values in clear; secure %zu bytes, %zu of %zu\n",
              bytes[0], found[0], total, bytes[1], found[1], total);
}
