// DDS Security on the bus (docs/protocol.md, "DDS Security"), the three real executables over
// loopback in the transport-check mode, with the material of scripts/make_security.sh:
//  - with every node's own identity and permissions the run passes;
//  - a node with a certificate that is not one, with a certificate of another CA, with expired
//    permissions, or with a whole identity of another CA is refused: the run does not start, and
//    the refused node's error (or, for a foreign identity, its handshake error) names the node and
//    the reason;
//  - a node's permissions decide what it may publish: structure_node's identity cannot publish the
//    coupler's commands, nor use the fluid's pressure topic, and can publish its status.
// Skipped when the machine has no openssl or no Cyclone security plugins (make_security.sh exit 77).
// Domains 190..195 (NodeRun 40..45): no plain participant of another test meets these secure ones.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/integration/node_run.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kProfile = AERO_SOURCE_DIR "/configs/dds/loopback.xml";

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
void spit(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

/// Runs `cmd` with /bin/sh; its exit code.
int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

/// scripts/make_security.sh DIR for `run`'s domain and run id; false (the test skips) when the
/// machine lacks openssl or the plugins.
bool make_security(const fs::path& dir, const NodeRun& run) {
  const int rc = sh(std::string(AERO_SOURCE_DIR) + "/scripts/make_security.sh '" + dir.string() + "' --domain " +
                    std::to_string(run.domain()) + " --run-id '" + run.run_id() + "' --days 1 > '" + dir.string() +
                    ".log' 2>&1");
  if (rc == 77) return false;
  EXPECT_EQ(rc, 0) << slurp(dir.string() + ".log");
  return rc == 0;
}

/// Signs `xml` (a permissions document) with the run's CA into `p7s`.
void sign(const fs::path& sec, const fs::path& xml, const fs::path& p7s) {
  ASSERT_EQ(sh("openssl smime -sign -in '" + xml.string() + "' -text -out '" + p7s.string() + "' -signer '" +
               (sec / "ca_cert.pem").string() + "' -inkey '" + (sec / "ca_key.pem").string() + "' 2>/dev/null"),
            0);
}

std::vector<std::string> args_with_security(const fs::path& sec, const std::string& node) {
  std::vector<std::string> a = sets({"coupler.mode=\"transport-check\"", "coupler.steps=10",
                                     "coupler.min_subiterations=2", "coupler.max_subiterations=2",
                                     "coupler.node_timeout_s=6"});
  a.insert(a.end(), {"--dds-profile", kProfile + "," + (sec / node / "security.xml").string()});
  return a;
}

/// Starts the three nodes, each with its security fragment under `sec`; returns their exit codes.
std::map<std::string, int> run_secure(NodeRun& run, const fs::path& sec) {
  std::map<std::string, int> code;
  for (const auto& n : kNodes) run.start(n, args_with_security(sec, n));
  for (const auto& n : kNodes) code[n] = run[n].wait(60.0);
  return code;
}

/// The run did not start: every node exits non-zero, none passed the check; `node`'s error line
/// names it and contains `reason`. Prints that line.
void expect_refused(NodeRun& run, const std::map<std::string, int>& code, const std::string& node,
                    const std::string& reason) {
  for (const auto& n : kNodes) {
    EXPECT_NE(code.at(n), 0) << n << ":\n"
                             << run[n].log();
    EXPECT_NE(code.at(n), -1) << n << " still runs:\n"
                              << run[n].log();
    EXPECT_THAT(run[n].log(), ::testing::Not(HasSubstr("transport check passed"))) << n;
  }
  const std::string log = run[node].log();
  const auto at = log.find("[" + node + "] ERROR ");  // its one final line (docs/exit_codes.md)
  ASSERT_NE(at, std::string::npos) << log;
  const std::string line = log.substr(at, log.find('\n', at) - at);
  EXPECT_THAT(line, HasSubstr(reason)) << line;
  std::printf("refused: %s\n", line.c_str());
}

TEST(IntegrationSecurity, EveryNodeWithItsOwnIdentityAndPermissionsRuns) {
  NodeRun run(40, "-secure");
  const fs::path sec = run.dir() / "material";
  if (!make_security(sec, run)) GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  const auto code = run_secure(run, sec / "security");
  for (const auto& n : kNodes) EXPECT_EQ(code.at(n), 0) << n << ":\n"
                                                        << run[n].log();
  EXPECT_THAT(run["coupler_node"].log(), HasSubstr("transport check passed: 20 exchanges"));
}

TEST(IntegrationSecurity, ANodeWhoseCertificateIsNotOneIsRefused) {
  NodeRun run(41, "-secure");
  const fs::path sec = run.dir() / "material";
  if (!make_security(sec, run)) GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  spit(sec / "security" / "fluid_node" / "cert.pem",
       "-----BEGIN CERTIFICATE-----\nbm90IGEgY2VydGlmaWNhdGU=\n-----END CERTIFICATE-----\n");
  expect_refused(run, run_secure(run, sec / "security"), "fluid_node",
                 "DDS Security refused fluid_node on domain " + std::to_string(run.domain()));
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("Failed to parse certificate"));
}

TEST(IntegrationSecurity, ANodeWithACertificateOfAnotherCaIsRefused) {
  NodeRun run(42, "-secure");
  const fs::path sec = run.dir() / "material", other = run.dir() / "other";
  if (!make_security(sec, run) || !make_security(other, run))
    GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  // The run's trust anchor, but the certificate and key of another CA's fluid_node.
  for (const char* f : {"cert.pem", "key.pem"})
    fs::copy_file(other / "security" / "fluid_node" / f, sec / "security" / "fluid_node" / f,
                  fs::copy_options::overwrite_existing);
  expect_refused(run, run_secure(run, sec / "security"), "fluid_node", "unable to get local issuer certificate");
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("DDS Security refused fluid_node"));
}

TEST(IntegrationSecurity, ANodeWithExpiredPermissionsIsRefused) {
  NodeRun run(43, "-secure");
  const fs::path sec = run.dir() / "material";
  if (!make_security(sec, run)) GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  const fs::path p = sec / "security" / "structure_node";
  std::string xml = slurp(p / "permissions.xml");
  const auto a = xml.find("<validity>"), b = xml.find("</validity>");
  xml.replace(a, b - a, "<validity><not_before>2025-01-01T00:00:00</not_before><not_after>2026-01-01T00:00:00</not_after>");
  spit(p / "permissions.xml", xml);
  sign(sec / "security", p / "permissions.xml", p / "permissions.p7s");
  expect_refused(run, run_secure(run, sec / "security"), "structure_node", "Permissions validity period expired");
}

TEST(IntegrationSecurity, ANodeOfAnotherCaCannotJoin) {
  // A whole foreign identity (its own CA as trust anchor): it starts, but no handshake succeeds.
  NodeRun run(44, "-secure");
  const fs::path sec = run.dir() / "material", other = run.dir() / "other";
  if (!make_security(sec, run) || !make_security(other, run))
    GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  fs::copy_file(other / "security" / "fluid_node" / "security.xml", sec / "security" / "fluid_node" / "security.xml",
                fs::copy_options::overwrite_existing);
  expect_refused(run, run_secure(run, sec / "security"), "fluid_node", "meanwhile DDS Security refused");
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("Certificate not valid"));
  EXPECT_THAT(run["coupler_node"].log(), HasSubstr("fluid_node did not appear"));
}

TEST(IntegrationSecurity, ANodesPermissionsDecideWhatItMayPublish) {
  // structure_node's identity, in this process: its status yes, the coupler's commands no, and
  // the fluid's pressure topic not at all.
  NodeRun run(45, "-secure");
  const fs::path sec = run.dir() / "material";
  if (!make_security(sec, run)) GTEST_SKIP() << "no openssl or no Cyclone DDS Security plugins here";
  transport::SessionOptions o;
  o.node = transport::kStructureNode;
  o.run_id = run.run_id();
  o.domain = run.domain();
  o.dds_profile = kProfile + "," + (sec / "security" / "structure_node" / "security.xml").string();
  o.config_hash = "0123456789abcdef";
  o.mode = "transport-check";
  transport::Session s(o);
  EXPECT_NO_THROW(s.writer<transport::Status>(transport::topics::kStatus, transport::QosKind::bulk));
  EXPECT_NO_THROW(s.reader<transport::Command>(transport::topics::kCommand, transport::QosKind::bulk));
  try {
    s.writer<transport::Command>(transport::topics::kCommand, transport::QosKind::bulk);
    FAIL() << "structure_node may publish commands";
  } catch (const transport::TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS Security does not allow structure_node to publish topic 'aero_command'"));
    std::printf("refused: %s\n", e.what());
  }
  try {
    s.writer<transport::SurfacePressure>(transport::topics::kFluidPressure, transport::QosKind::bulk);
    FAIL() << "structure_node may publish the fluid's pressure";
  } catch (const transport::TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS Security does not allow structure_node to use topic 'aero_fluid_pressure'"));
    std::printf("refused: %s\n", e.what());
  }
}

}  // namespace
}  // namespace aero::test
