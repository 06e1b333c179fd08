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
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "idl/transport/endpoints.hpp"
#include "idl/transport/participant.hpp"
#include "idl/transport/waitset.hpp"

namespace aero::transport {

inline constexpr const char* kAnnouncementTopic = "aero_announcement";

struct SessionOptions {
  std::string node;         ///< this node: fluid_node | structure_node | coupler_node
  std::string run_id;       ///< run id = DDS partition
  int domain = 0;           ///< DDS domain id
  std::string dds_profile;  ///< Cyclone XML profile; empty: default_dds_profile()
  std::string config_hash;  ///< hash of the resolved case configuration (hex)
  std::string mode;         ///< what the node runs on the bus, e.g. "transport-check"
  double lease_s = 3.0;     ///< liveliness lease [s]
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
    auto r = std::make_unique<Reader<M>>(participant_, topic, kind, options_.lease_s, std::move(expects), &bound_);
    Reader<M>& ref = *r;
    waitset_.attach(r->condition());
    endpoints_.push_back(std::move(r));
    return ref;
  }

  /// A header with this run's id and this node's process as sender.
  [[nodiscard]] SampleHeader header(std::int32_t step, std::int32_t subiteration, double time_s) const {
    return {options_.run_id, step, subiteration, time_s, options_.node, me_.host, me_.pid};
  }

  /// Publishes (or republishes) this node's announcement; `ready` once its endpoints matched.
  void announce(bool ready);

  /// Waits until every node of `peers` has announced (ready or, with `need_ready` false, not);
  /// checks that each announced this node's configuration hash and mode. Each peer is then bound
  /// to the process that announced it: this node takes that peer's samples only from it, and
  /// watches it. Throws TransportError naming the missing nodes on timeout, ConfigMismatch (also
  /// for a peer's process that announced another configuration and has left already), and
  /// RunIdInUse when the run id is taken on this domain: another process of this node's name is
  /// there (while this node is not yet ready), two processes announce one peer, or a peer already
  /// runs with another process of this node's name.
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

  /// The announcements of the peers this node is bound to, by node.
  [[nodiscard]] const std::map<std::string, Announcement>& peers() const { return announced_; }

  /// The run has started for this node (a physics node took its first command; the coupler
  /// joined): from then on a lost peer is lost, not a sign of a run id in use.
  void mark_running() { running_ = true; }

  /// True once this node refused to join a run id in use (RunIdInUse): it must then write nothing
  /// on the run's topics (no FAILED status, no ABORT), which belong to the other run.
  [[nodiscard]] bool refused() const { return refused_; }

  /// This node's process.
  [[nodiscard]] const NodeProcess& process() const { return me_; }

  /// How many times wait_until was entered, and whether it runs now (for the Watchdog: a node
  /// that waits on the bus notices an ABORT or a lost peer itself).
  [[nodiscard]] const std::atomic<std::uint64_t>& wait_entries() const { return wait_entries_; }
  [[nodiscard]] const std::atomic<bool>& waiting() const { return waiting_; }

  [[nodiscard]] const SessionOptions& options() const { return options_; }
  [[nodiscard]] const Participant& participant() const { return participant_; }
  [[nodiscard]] Participant& participant() { return participant_; }
  [[nodiscard]] std::string where() const { return participant_.where(); }

 private:
  /// Reads the announcement reader's instances (one a process): records new announcements and
  /// which processes are gone; a bound peer whose process is gone is lost.
  void scan_announcements();
  /// The live processes of `node` on this run id, this node's own process excepted.
  [[nodiscard]] std::vector<NodeProcess> alive_processes(const std::string& node) const;
  /// RunIdInUse when another process of this node's name is on this run id and this node is not
  /// yet ready (a ready node ignores later ones: they refuse themselves).
  void check_rivals();
  /// Marks this node refused and throws RunIdInUse naming the run id, the domain and `why`.
  [[noreturn]] void refuse_run(const std::string& why);
  [[nodiscard]] std::string describe(const std::string& node) const;
  [[nodiscard]] static std::string describe(const NodeProcess& p);
  /// For timeout messages: "; DDS Security refused ...: <Cyclone's reasons>" when the security
  /// plugins refused a remote participant or handshake since this session started, else "".
  [[nodiscard]] std::string security_refusals() const;
  /// True when every participant with an announcement writer matched to this node's reader has a
  /// reader matched to this node's announcement writer.
  [[nodiscard]] bool announcement_matched_by_every_process() const;
  /// True when `a` has another configuration hash or bus mode than this node's.
  [[nodiscard]] bool mismatched(const Announcement& a) const;
  /// Throws ConfigMismatch naming `p` (`left`: a process that has gone already) and what differs,
  /// after deliver_announcement to the other `peers`.
  [[noreturn]] void refuse_configuration(const std::vector<std::string>& peers, const NodeProcess& p,
                                         const Announcement& a, bool left);
  /// Before refusing a peer: wait for `peers` to appear and make sure they received this node's
  /// announcement, so that they refuse it too (by hash) or notice it leave, instead of waiting
  /// for it to appear: at most `timeout_s` [s] for them to appear, then at most a lease (1 s at
  /// least) for every live process's participant to match and acknowledge the announcement.
  void deliver_announcement(const std::vector<std::string>& peers, double timeout_s);

  SessionOptions options_;
  NodeProcess me_;                           // this node's process (node, host, pid)
  dds_log::Mark started_ = dds_log::mark();  // before the participant: its DDS Security messages count
  Participant participant_;                  // first: destroyed last
  WaitSet waitset_;
  Entity announce_writer_;
  Entity announce_reader_;
  std::vector<std::unique_ptr<EndpointBase>> endpoints_;
  struct ProcessState {
    Announcement announcement;
    bool alive = true;
  };
  std::map<NodeProcess, ProcessState> processes_;                // every process announced on this run id
  std::map<dds_instance_handle_t, NodeProcess> writer_process_;  // announcement writer -> process
  std::map<std::string, NodeProcess> bound_;                     // peer node -> the process this node runs with
  std::map<std::string, Announcement> announced_;                // peer node -> its bound process's announcement
  std::atomic<std::uint64_t> wait_entries_{0};
  std::atomic<bool> waiting_{false};
  bool ready_ = false;             // announced ready: a running node
  bool refused_ = false;           // refused a run id in use
  bool running_ = false;           // the run started (mark_running)
  std::set<std::string> gone_;     // announced, then lost its live writers
  std::set<std::string> watched_;  // peers whose loss ends the run
};

}  // namespace aero::transport
