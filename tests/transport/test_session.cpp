// Session and reader behaviour: the stale/foreign filter, the handshake's refusals and timeouts,
// the loss of a peer, the DDS profile. Error messages are checked for what a user needs.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/transport/test_util.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::transport {
namespace {

using ::testing::HasSubstr;

TEST(TransportReader, KeepsOnlyTheCurrentRunStepAndSubiteration) {
  Session s(test::options("filter"));
  auto& w = s.writer<SurfacePressure>("t_filter", QosKind::bulk);
  auto& r = s.reader<SurfacePressure>("t_filter", QosKind::bulk);
  w.wait_for_readers(1, 10.0);
  auto send = [&](const std::string& run, std::int32_t step, std::int32_t sub, const std::string& sender) {
    SurfacePressure p;
    p.header = {run, step, sub, 0.0, sender, "", 0};
    p.pressure_jump_pa = {static_cast<double>(100 * step + sub)};
    w.write(p);
  };
  const std::string run = s.options().run_id;
  send(run, 3, 1, "fluid_node");            // stale: earlier subiteration
  send("another-run", 3, 2, "fluid_node");  // foreign
  send(run, 2, 7, "fluid_node");            // stale: earlier step
  send(run, 3, 2, "structure_node");        // another sender: kept for its consumer
  send(run, 3, 2, "fluid_node");            // the one
  s.wait_until([&] { return r.pending() == 4; }, 10.0, "4 samples of this run");
  const auto got = r.take({3, 2, "fluid_node"});
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->pressure_jump_pa, std::vector<double>{302.0});
  EXPECT_EQ(r.dropped(), 3u) << "one foreign and two stale samples must be dropped";
  EXPECT_EQ(r.pending(), 1u);
  EXPECT_EQ(r.take({3, 2, "structure_node"})->header.sender, "structure_node");
  EXPECT_FALSE(r.take({3, 2, "fluid_node"}).has_value());
}

TEST(TransportReader, TakesABoundPeersSamplesOnlyFromItsProcess) {
  // The coupler binds fluid_node to the process that announced it (here: this one); a sample
  // that claims to come from fluid_node but from another process (a second run started with the
  // same domain and run id) is foreign.
  Session coupler(test::options("coupler_node"));
  Session fluid(test::options("fluid_node"));
  auto& w = fluid.writer<SurfacePressure>("t_bound", QosKind::bulk);
  auto& r = coupler.reader<SurfacePressure>("t_bound", QosKind::bulk);
  fluid.announce(false);
  coupler.announce(false);
  coupler.await_peers({"fluid_node"}, 10.0);
  ASSERT_EQ(coupler.peers().at("fluid_node").pid, fluid.process().pid);
  w.wait_for_readers(1, 10.0);
  SurfacePressure p;
  p.header = fluid.header(1, 1, 0.0);
  p.header.sender_pid = fluid.process().pid + 1;  // another process of the same name
  p.pressure_jump_pa = {1.0};
  w.write(p);
  p.header = fluid.header(1, 1, 0.0);
  p.pressure_jump_pa = {2.0};
  w.write(p);
  coupler.wait_until([&] { return r.pending() + r.dropped() == 2; }, 10.0, "both samples");
  EXPECT_EQ(r.dropped(), 1u);
  const auto got = r.take({1, 1, "fluid_node"});
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->pressure_jump_pa, std::vector<double>{2.0});
  EXPECT_EQ(got->header.sender_host, fluid.process().host);
}

TEST(TransportHandshake, RefusesAPeerWithAnotherConfigurationHash) {
  Session coupler(test::options("coupler_node", "1111111111111111"));
  Session fluid(test::options("fluid_node", "2222222222222222"));
  fluid.announce(false);
  coupler.announce(false);
  try {
    coupler.await_peers({"fluid_node"}, 10.0);
    FAIL() << "a peer with another configuration hash was accepted";
  } catch (const ConfigMismatch& e) {
    EXPECT_THAT(e.what(), HasSubstr("refusing fluid_node"));
    EXPECT_THAT(e.what(), HasSubstr("its configuration hash is 2222222222222222, mine is 1111111111111111"));
    EXPECT_THAT(e.what(), HasSubstr("same --config and --set"));
  }
}

TEST(TransportHandshake, RefusesAPeerWithAnotherConfigurationHashThatHasLeftAlready) {
  // The race of two mismatched nodes on a loaded machine: the fluid reads the coupler first,
  // refuses it and exits before the coupler looks; the coupler holds the fluid's announcement only
  // as a process that is gone. It must still refuse it by hash, not report "did not appear".
  Session coupler(test::options("coupler_node", "1111111111111111"));
  coupler.announce(false);
  std::int32_t fluid_pid = 0;
  {
    Session fluid(test::options("fluid_node", "2222222222222222"));
    fluid_pid = fluid.process().pid;
    fluid.announce(false);
    // Refusing waits until the coupler has acknowledged the fluid's announcement.
    EXPECT_THROW(fluid.await_peers({"coupler_node"}, 10.0), ConfigMismatch);
  }  // the fluid leaves
  try {
    coupler.await_peers({"fluid_node"}, 5.0);
    FAIL() << "a peer with another configuration hash was accepted";
  } catch (const ConfigMismatch& e) {
    EXPECT_THAT(e.what(), HasSubstr("refusing fluid_node (pid " + std::to_string(fluid_pid)));
    EXPECT_THAT(e.what(), HasSubstr("which announced and has left already): its configuration hash is "
                                    "2222222222222222, mine is 1111111111111111"));
  } catch (const TransportError& e) {
    FAIL() << "not refused by its hash: " << e.what();
  }
}

TEST(TransportHandshake, NamesTheNodeThatDidNotAppearAndWhere) {
  Session coupler(test::options("coupler_node"));
  coupler.announce(false);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    coupler.await_peers({"fluid_node", "structure_node"}, 0.5);
    FAIL() << "no peer, yet no timeout";
  } catch (const TransportError& e) {
    const std::string m = e.what();
    EXPECT_THAT(m, HasSubstr("fluid_node, structure_node did not appear within 0.5"));
    EXPECT_THAT(m, HasSubstr("domain " + std::to_string(test::unique_domain())));
    EXPECT_THAT(m, HasSubstr("partition '" + test::unique_run_id() + "'"));
    EXPECT_THAT(m, HasSubstr("DDS profile /"));
    EXPECT_THAT(m, HasSubstr("loopback.xml"));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

TEST(TransportLiveliness, APeerThatGoesAwayIsNamed) {
  Session coupler(test::options("coupler_node"));
  auto peer = std::make_unique<Session>(test::options("fluid_node"));
  peer->announce(true);
  coupler.announce(true);
  coupler.await_peers({"fluid_node"}, 10.0, true);
  peer.reset();  // the peer's participant is deleted without a STOP
  try {
    coupler.wait_until([] { return false; }, 10.0, "nothing");
    FAIL() << "the loss of fluid_node went unnoticed";
  } catch (const PeerLost& e) {
    EXPECT_EQ(e.node(), "fluid_node");
    EXPECT_THAT(e.what(), HasSubstr("lost fluid_node (pid "));
  }
}

TEST(TransportLiveliness, ARunAbortedByTheCouplerCarriesItsReason) {
  Session coupler(test::options("coupler_node"));
  Session fluid(test::options("fluid_node"));
  CouplerLink c(coupler, {"fluid_node"}, 10.0);
  NodeLink f(fluid, 10.0);
  fluid.announce(false);
  coupler.announce(false);
  fluid.await_peers({"coupler_node"}, 10.0);
  coupler.await_peers({"fluid_node"}, 10.0);
  coupler.await_endpoints(10.0);
  fluid.await_endpoints(10.0);
  c.abort("structure_node failed: out of memory");
  try {
    f.next_command();
    FAIL() << "ABORT was not raised";
  } catch (const RunAborted& e) {
    EXPECT_THAT(e.what(), HasSubstr("the coupler aborted the run: structure_node failed: out of memory"));
  }
}

TEST(TransportProfile, TheDefaultIsTheLoopbackProfileOfTheSourceTree) {
  const std::string p = default_dds_profile();
  EXPECT_THAT(p, HasSubstr("configs/dds/loopback.xml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(p)) << p;
}

TEST(TransportProfile, TheLoopbackProfileNeverLeavesTheLoopbackInterface) {
  std::ifstream f(default_dds_profile());
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string xml = ss.str();
  EXPECT_THAT(xml, HasSubstr("<AllowMulticast>false</AllowMulticast>"));
  EXPECT_THAT(xml, HasSubstr("<ParticipantIndex>auto</ParticipantIndex>"));
  std::size_t n = 0;
  for (std::size_t at = xml.find("address=\""); at != std::string::npos; at = xml.find("address=\"", at + 1), ++n)
    EXPECT_EQ(xml.substr(at + 9, 10), "127.0.0.1\"") << "a non-loopback address in the loopback profile";
  EXPECT_EQ(n, 2u) << "the interface and the one peer";
}

TEST(TransportProfile, AMissingProfileIsAnActionableError) {
  SessionOptions o = test::options("fluid_node");
  o.dds_profile = "/nonexistent/profile.xml";
  try {
    Session s(o);
    FAIL() << "a missing profile was accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS profile '/nonexistent/profile.xml' not found"));
    EXPECT_THAT(e.what(), HasSubstr("--dds-profile"));
  }
}

TEST(TransportProfile, SeveralProfilesAreMergedInOrderAndAMissingOneIsNamed) {
  // FILE,FILE: e.g. a host's network profile, then a node's DDS Security fragment.
  const std::filesystem::path extra = std::filesystem::temp_directory_path() / (test::unique_run_id() + ".xml");
  {
    std::ofstream f(extra);
    f << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><Internal>"
         "<WriterLingerDuration>50ms</WriterLingerDuration></Internal></Domain></CycloneDDS>\n";
  }
  SessionOptions o = test::options("fluid_node");
  o.dds_profile = default_dds_profile() + "," + extra.string();
  {
    Session s(o);
    EXPECT_THAT(s.where(), HasSubstr("loopback.xml," + extra.string()));
  }
  o.dds_profile = default_dds_profile() + ",/nonexistent/security.xml";
  try {
    Session s(o);
    FAIL() << "a missing second profile was accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS profile '/nonexistent/security.xml' (of '"));
    EXPECT_THAT(e.what(), HasSubstr("--dds-profile FILE[,FILE...]"));
  }
  std::filesystem::remove(extra);
}

TEST(TransportProfile, CyclonesOwnReasonIsInTheError) {
  // Cyclone refuses a profile with an element it does not know; its message is quoted.
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / (test::unique_run_id() + ".xml");
  {
    std::ofstream f(bad);
    f << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General>"
         "<NoSuchSetting>1</NoSuchSetting></General></Domain></CycloneDDS>\n";
  }
  SessionOptions o = test::options("fluid_node");
  o.dds_profile = bad.string();
  try {
    Session s(o);
    FAIL() << "a profile Cyclone cannot read was accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fluid_node: cannot create a DDS participant on domain"));
    EXPECT_THAT(e.what(), HasSubstr("NoSuchSetting"));
  }
  std::filesystem::remove(bad);
}

TEST(TransportProfile, ARunIdThatIsNotAPartitionNameIsRefused) {
  SessionOptions o = test::options("fluid_node");
  o.run_id = "run*";
  EXPECT_THROW(Session s(o), TransportError);
}

}  // namespace
}  // namespace aero::transport
