// A round trip of every IDL type through Cyclone DDS in one process: a writer and a reader of
// each topic in one participant, every field compared after the trip.
#include <gtest/gtest.h>

#include "tests/transport/test_util.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::transport {
namespace {

class TransportRoundTrip : public ::testing::Test {
 protected:
  TransportRoundTrip() : session(test::options("round_trip")) {}

  /// Writes `m` on a fresh topic and returns what the reader took.
  template <class M>
  M trip(const M& m, QosKind kind, const std::string& topic) {
    auto& w = session.writer<M>(topic, kind);
    auto& r = session.reader<M>(topic, kind);
    w.wait_for_readers(1, 10.0);
    w.write(m);
    std::optional<M> got;
    session.wait_until(
        [&] {
          got = r.take_next();
          return got.has_value();
        },
        10.0, "the sample on " + topic);
    return *got;
  }

  SampleHeader header(std::int32_t step, std::int32_t sub) const { return session.header(step, sub, 0.125 * step); }

  Session session;
};

void expect_header(const SampleHeader& got, const SampleHeader& sent) {
  EXPECT_EQ(got.run_id, sent.run_id);
  EXPECT_EQ(got.step, sent.step);
  EXPECT_EQ(got.subiteration, sent.subiteration);
  EXPECT_EQ(got.time_s, sent.time_s);
  EXPECT_EQ(got.sender, sent.sender);
  EXPECT_EQ(got.sender_host, sent.sender_host);
  EXPECT_EQ(got.sender_pid, sent.sender_pid);
  EXPECT_FALSE(got.sender_host.empty());
  EXPECT_EQ(got.sender_pid, static_cast<std::int32_t>(getpid()));
}

std::vector<double> ramp(std::size_t n, double scale) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = scale * (static_cast<double>(k) - 0.5 * static_cast<double>(n)) / 3.0;
  return v;
}

TEST_F(TransportRoundTrip, InterfaceMeshOfBaselineSize) {
  InterfaceMesh m;
  m.header = header(0, 0);
  const int n = 141 * 109;
  for (int k = 0; k < n; ++k) m.point_ids.push_back(1000 + k);
  m.coordinates_m = ramp(3 * n, 1e-3);
  m.quads = {0, 1, 142, 141, 1, 2, 143, 142};
  const InterfaceMesh got = trip(m, QosKind::latched, "t_mesh");
  expect_header(got.header, m.header);
  EXPECT_EQ(got.point_ids, m.point_ids);
  EXPECT_EQ(got.coordinates_m, m.coordinates_m);
  EXPECT_EQ(got.quads, m.quads);
}

TEST_F(TransportRoundTrip, InterfaceMeshWithoutConnectivity) {
  InterfaceMesh m;
  m.header = header(0, 0);
  m.point_ids = {7};
  m.coordinates_m = {0.1, 0.2, -0.3};
  const InterfaceMesh got = trip(m, QosKind::latched, "t_mesh_noquads");
  EXPECT_EQ(got.point_ids, m.point_ids);
  EXPECT_EQ(got.coordinates_m, m.coordinates_m);
  EXPECT_TRUE(got.quads.empty());
}

TEST_F(TransportRoundTrip, DisplacementOfBaselineSize) {
  Displacement d;
  d.header = header(12, 3);
  d.translation_m = ramp(3 * 15369, 1e-4);
  d.rotation_rad = ramp(3 * 15369, -2e-4);
  const Displacement got = trip(d, QosKind::bulk, "t_displacement");
  expect_header(got.header, d.header);
  EXPECT_EQ(got.translation_m, d.translation_m);
  EXPECT_EQ(got.rotation_rad, d.rotation_rad);
}

TEST_F(TransportRoundTrip, SurfacePressure) {
  SurfacePressure p;
  p.header = header(4, 1);
  p.pressure_jump_pa = ramp(15369, 37.0);
  const SurfacePressure got = trip(p, QosKind::bulk, "t_pressure");
  expect_header(got.header, p.header);
  EXPECT_EQ(got.pressure_jump_pa, p.pressure_jump_pa);
}

TEST_F(TransportRoundTrip, StructuralLoads) {
  StructuralLoads l;
  l.header = header(5, 2);
  l.pressure_jump_pa = ramp(3721, -11.0);
  const StructuralLoads got = trip(l, QosKind::bulk, "t_loads");
  expect_header(got.header, l.header);
  EXPECT_EQ(got.pressure_jump_pa, l.pressure_jump_pa);
}

TEST_F(TransportRoundTrip, CommandOfEveryKind) {
  auto& w = session.writer<Command>("t_command", QosKind::bulk);
  auto& r = session.reader<Command>("t_command", QosKind::bulk);
  w.wait_for_readers(1, 10.0);
  const std::vector<CommandKind> kinds = {CommandKind::init, CommandKind::subiterate, CommandKind::commit,
                                          CommandKind::checkpoint, CommandKind::restart, CommandKind::stop,
                                          CommandKind::abort};
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    Command c;
    c.header = header(static_cast<std::int32_t>(i), 1);
    c.kind = kinds[i];
    c.target = i % 2 ? "fluid_node" : "";
    c.dt_s = 1e-4 * static_cast<double>(i + 1);
    c.reason = std::string("because ") + to_string(kinds[i]);
    w.write(c);
  }
  std::vector<Command> got;
  session.wait_until(
      [&] {
        while (auto c = r.take_next()) got.push_back(*c);
        return got.size() == kinds.size();
      },
      10.0, "7 commands");
  for (std::size_t i = 0; i < kinds.size(); ++i) {  // KEEP_ALL RELIABLE: all, in order
    EXPECT_EQ(got[i].kind, kinds[i]);
    EXPECT_EQ(got[i].header.step, static_cast<std::int32_t>(i));
    EXPECT_EQ(got[i].target, i % 2 ? "fluid_node" : "");
    EXPECT_EQ(got[i].dt_s, 1e-4 * static_cast<double>(i + 1));
    EXPECT_EQ(got[i].reason, std::string("because ") + to_string(kinds[i]));
  }
}

TEST_F(TransportRoundTrip, StatusOfEveryState) {
  auto& w = session.writer<Status>("t_status", QosKind::bulk);
  auto& r = session.reader<Status>("t_status", QosKind::bulk);
  w.wait_for_readers(1, 10.0);
  const std::vector<NodeState> states = {NodeState::ready, NodeState::subiterated, NodeState::committed,
                                         NodeState::checkpointed, NodeState::stopped, NodeState::failed};
  for (std::size_t i = 0; i < states.size(); ++i) {
    Status s;
    s.header = header(3, static_cast<std::int32_t>(i));
    s.node = "structure_node";
    s.state = states[i];
    s.residual = 1.5e-7 * static_cast<double>(i);
    s.iterations = static_cast<std::int32_t>(10 + i);
    s.message = "state " + std::to_string(i);
    w.write(s);
  }
  std::vector<Status> got;
  session.wait_until(
      [&] {
        while (auto s = r.take_next()) got.push_back(*s);
        return got.size() == states.size();
      },
      10.0, "6 statuses");
  for (std::size_t i = 0; i < states.size(); ++i) {
    EXPECT_EQ(got[i].state, states[i]);
    EXPECT_EQ(got[i].node, "structure_node");
    EXPECT_EQ(got[i].residual, 1.5e-7 * static_cast<double>(i));
    EXPECT_EQ(got[i].iterations, static_cast<std::int32_t>(10 + i));
    EXPECT_EQ(got[i].message, "state " + std::to_string(i));
  }
}

TEST_F(TransportRoundTrip, AnnouncementThroughTheHandshake) {
  // The announcement type travels through Session::announce / await_peers: a second session in
  // this process plays the peer.
  SessionOptions o = test::options("peer_node");
  Session peer(o);
  peer.announce(true);
  session.announce(false);
  session.await_peers({"peer_node"}, 10.0, /*need_ready=*/true);
  const Announcement& a = session.peers().at("peer_node");
  EXPECT_EQ(a.node, "peer_node");
  EXPECT_EQ(a.run_id, o.run_id);
  EXPECT_EQ(a.config_hash, o.config_hash);
  EXPECT_EQ(a.mode, "unit-test");
  EXPECT_EQ(a.pid, static_cast<std::int32_t>(getpid()));
  EXPECT_FALSE(a.host.empty());
  EXPECT_TRUE(a.ready);
  EXPECT_TRUE(a.peers.empty()) << "the peer runs with nobody";
  // Once bound, this session's ready announcement names the peer's process.
  session.announce(true);
  peer.await_peers({"round_trip"}, 10.0, /*need_ready=*/true);
  const Announcement& b = peer.peers().at("round_trip");
  ASSERT_EQ(b.peers.size(), 1u);
  EXPECT_EQ(b.peers[0], peer.process());
}

}  // namespace
}  // namespace aero::transport
