#pragma once
// One node's presence on the bus: its participant, its endpoints, the handshake and the
// watch on its peers' liveliness. The DDS plumbing every bus mode shares.
//
// Call order:
//   Session s(options);                                   // participant on domain/partition
//   auto& w = s.writer<Displacement>(topic, QosKind::bulk, {{"fluid_node"}});   // endpoints...
//   auto& r = s.reader<SurfacePressure>(topic, QosKind::bulk, {{"fluid_node"}});
//   s.announce(false);                  // "joining": my name and configuration hash
//   s.await_peers({...}, timeout);      // peers announced, same hash (else ConfigMismatch)
//   s.await_endpoints(timeout);         // every endpoint matched the peers it expects
//   s.announce(true);                   // "ready": I take commands
//   s.await_peers_ready({...}, timeout) // (coupler) every node is ready
//   s.wait_until(pred, timeout, what);  // the run: drain, check liveliness, test pred, wait
//
// Liveliness: every writer offers AUTOMATIC liveliness with the run's lease. A watched peer
// whose announcement loses its last live writer (lease expired: killed, hung, cut off; or the
// participant deleted) makes wait_until / check_peers throw PeerLost naming it.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "transport/endpoints.hpp"
#include "transport/participant.hpp"
#include "transport/waitset.hpp"

namespace aero::transport {

inline constexpr const char* kAnnouncementTopic = "aero_announcement";

struct SessionOptions {
  std::string node;             ///< this node: fluid_node | structure_node | coupler_node
  std::string run_id;           ///< run id = DDS partition
  int domain = 0;               ///< DDS domain id
  std::string dds_profile;      ///< Cyclone XML profile; empty: default_dds_profile()
  std::string config_hash;      ///< hash of the resolved case configuration (hex)
  std::string mode;             ///< what the node runs on the bus, e.g. "transport-check"
  double lease_s = 3.0;         ///< liveliness lease [s]
};

class Session {
 public:
  explicit Session(SessionOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  template <class M>
  Writer<M>& writer(const std::string& topic, QosKind kind, Expectation expects = {}) {
    auto w = std::make_unique<Writer<M>>(participant_, topic, kind, options_.lease_s, std::move(expects));
    Writer<M>& ref = *w;
    endpoints_.push_back(std::move(w));
    return ref;
  }

  template <class M>
  Reader<M>& reader(const std::string& topic, QosKind kind, Expectation expects = {}) {
    auto r = std::make_unique<Reader<M>>(participant_, topic, kind, options_.lease_s, std::move(expects));
    Reader<M>& ref = *r;
    waitset_.attach(r->condition());
    endpoints_.push_back(std::move(r));
    return ref;
  }

  /// A header with this run's id and this node as sender.
  [[nodiscard]] SampleHeader header(std::int32_t step, std::int32_t subiteration, double time_s) const {
    return {options_.run_id, step, subiteration, time_s, options_.node};
  }

  /// Publishes (or republishes) this node's announcement; `ready` once its endpoints matched.
  void announce(bool ready);

  /// Waits until every node of `peers` has announced (ready or, with `need_ready` false, not);
  /// checks that each announced this node's configuration hash and mode. From then on the peers
  /// are watched. Throws TransportError naming the missing nodes on timeout, ConfigMismatch.
  void await_peers(const std::vector<std::string>& peers, double timeout_s, bool need_ready = false);

  /// Waits until every endpoint matched as many remote endpoints as the peers it expects.
  void await_endpoints(double timeout_s);

  /// Drains every reader, checks the watched peers, and returns when `ready()` is true; waits on
  /// the readers in between. Throws PeerLost, or TransportError naming `what` after timeout_s.
  void wait_until(const std::function<bool()>& ready, double timeout_s, const std::string& what);

  /// Waits for the sample of `key` on `reader` (see wait_until); `what` names it for messages.
  template <class M>
  M await(Reader<M>& reader, const SampleKey& key, double timeout_s, const std::string& what) {
    std::optional<M> got;
    wait_until([&] { return (got = reader.take(key)).has_value(); }, timeout_s,
               what + " (step " + std::to_string(key.step) + ", subiteration " + std::to_string(key.subiteration) +
                   (key.sender.empty() ? "" : ", from " + key.sender) + ")");
    return std::move(*got);
  }

  /// Throws PeerLost when a watched peer is gone.
  void check_peers();

  /// True once `peer` announced and then lost its live writers (killed, stopped, cut off).
  [[nodiscard]] bool lost(const std::string& peer) const { return gone_.count(peer) > 0; }

  /// Stops watching `peer` (it was told to stop and answered).
  void release(const std::string& peer) { watched_.erase(peer); }

  /// Announcements seen, by node.
  [[nodiscard]] const std::map<std::string, Announcement>& peers() const { return announced_; }

  [[nodiscard]] const SessionOptions& options() const { return options_; }
  [[nodiscard]] const Participant& participant() const { return participant_; }
  [[nodiscard]] std::string where() const { return participant_.where(); }

 private:
  /// Reads the announcement reader's instances: records new announcements and which ones are gone.
  void scan_announcements();
  [[nodiscard]] std::string describe(const std::string& node) const;
  /// For timeout messages: "; DDS Security refused ...: <Cyclone's reasons>" when the security
  /// plugins refused a remote participant or handshake since this session started, else "".
  [[nodiscard]] std::string security_refusals() const;
  /// Before refusing a peer: wait for `peers` to appear and make sure they received this node's
  /// announcement, so that they refuse it too (by hash) or notice it leave, instead of waiting
  /// for it to appear. At most `timeout_s` [s].
  void deliver_announcement(const std::vector<std::string>& peers, double timeout_s);

  SessionOptions options_;
  dds_log::Mark started_ = dds_log::mark();  // before the participant: its DDS Security messages count
  Participant participant_;  // first: destroyed last
  WaitSet waitset_;
  Entity announce_writer_;
  Entity announce_reader_;
  std::vector<std::unique_ptr<EndpointBase>> endpoints_;
  std::map<std::string, Announcement> announced_;
  std::map<dds_instance_handle_t, std::string> writer_node_;  // publication handle -> node
  std::set<std::string> gone_;     // announced, then lost its live writers
  std::set<std::string> watched_;  // peers whose loss ends the run
};

}  // namespace aero::transport
