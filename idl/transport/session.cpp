#include "idl/transport/session.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <thread>
#include <unistd.h>

#include "idl/transport/dds_log.hpp"
#include "idl/transport/error.hpp"

namespace aero::transport {

namespace {
std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}
/// A duration for messages: "2", "0.5", "1.5" [s].
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Session::Session(SessionOptions options)
    : options_(std::move(options)),
      me_{options_.node, host_name(), static_cast<std::int32_t>(getpid())},
      participant_(ParticipantOptions{options_.node, options_.domain, options_.run_id, options_.dds_profile, options_.lease_s}),
      waitset_(participant_.get()) {
  const Qos q = make_qos(QosKind::latched, options_.lease_s);
  const dds_entity_t topic = participant_.topic(kAnnouncementTopic, Wire<Announcement>::descriptor());
  const dds_log::Mark before = dds_log::mark();
  announce_writer_ = Entity(participant_.checked_endpoint(dds_create_writer(participant_.publisher(), topic, q.get(), nullptr),
                                                          true, kAnnouncementTopic, before));
  announce_reader_ = Entity(participant_.checked_endpoint(
      dds_create_reader(participant_.subscriber(), topic, q.get(), nullptr), false, kAnnouncementTopic, before));
  check_dds(dds_set_status_mask(announce_reader_.get(), DDS_DATA_AVAILABLE_STATUS | DDS_LIVELINESS_CHANGED_STATUS),
            "cannot set the status mask of the announcement reader");
  waitset_.attach(announce_reader_.get());
}

Session::~Session() {
  // Readers before the waitset they are attached to; the participant last (member order).
  endpoints_.clear();
}

void Session::announce(bool ready) {
  Announcement a{options_.node, options_.run_id, options_.config_hash, options_.mode, me_.pid, me_.host, ready, {}};
  for (const auto& [node, process] : bound_) a.peers.push_back(process);
  std::vector<aero_bus_NodeProcess> storage;
  const aero_bus_Announcement c = Wire<Announcement>::view(a, storage);
  check_dds(dds_write(announce_writer_.get(), &c), options_.node + ": cannot publish its announcement on " + where());
  if (ready) ready_ = true;
}

void Session::scan_announcements() {
  dds_liveliness_changed_status_t lc{};
  dds_get_liveliness_changed_status(announce_reader_.get(), &lc);  // resets the status
  constexpr int kBatch = 256;                                      // instances: the processes of this run id (3 a run; dead ones stay)
  std::vector<void*> samples(kBatch, nullptr);
  std::vector<dds_sample_info_t> infos(kBatch);
  // read, not take: the announcements stay, and their instance states say who is alive.
  const dds_return_t n = dds_read(announce_reader_.get(), samples.data(), infos.data(), kBatch, kBatch);
  check_dds(n, options_.node + ": cannot read announcements on " + where());
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* c = static_cast<const aero_bus_Announcement*>(samples[static_cast<std::size_t>(i)]);
    const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
    // The key fields (node, host, pid) are set in invalid samples (instance state changes) too.
    const NodeProcess key{c->node ? c->node : "", c->host ? c->host : "", c->pid};
    if (info.valid_data) {
      Announcement a = Wire<Announcement>::from_c(*c);
      if (a.run_id != options_.run_id) continue;
      processes_[key].announcement = std::move(a);
      writer_process_[info.publication_handle] = key;
    }
    if (auto it = processes_.find(key); it != processes_.end()) it->second.alive = info.instance_state == DDS_IST_ALIVE;
  }
  if (n > 0) dds_return_loan(announce_reader_.get(), samples.data(), n);
  // The liveliness status names the writer whose liveliness changed last.
  if (lc.not_alive_count_change > 0)
    if (auto it = writer_process_.find(lc.last_publication_handle); it != writer_process_.end())
      processes_[it->second].alive = false;
  for (const auto& [node, process] : bound_) {
    const ProcessState& st = processes_[process];
    announced_[node] = st.announcement;
    if (!st.alive) gone_.insert(node);
  }
}

std::vector<NodeProcess> Session::alive_processes(const std::string& node) const {
  std::vector<NodeProcess> out;
  for (const auto& [key, st] : processes_)
    if (key.node == node && st.alive && !(key == me_)) out.push_back(key);
  return out;
}

std::string Session::describe(const NodeProcess& p) {
  return p.node + " (pid " + std::to_string(p.pid) + " on " + p.host + ")";
}

void Session::refuse_run(const std::string& why) {
  refused_ = true;
  throw RunIdInUse(options_.node + ": run id '" + options_.run_id + "' on DDS domain " +
                   std::to_string(options_.domain) + " is in use: " + why +
                   "; this node does not join it (give this run another --run-id or --domain: scripts/run.sh "
                   "picks fresh ones for every run; or stop the other run first)");
}

void Session::check_rivals() {
  if (ready_) return;  // a running node ignores a process that takes its name later: that one refuses itself
  for (const NodeProcess& r : alive_processes(options_.node)) {
    const Announcement& a = processes_.at(r).announcement;
    refuse_run(describe(r) + (a.ready ? " is running it" : " is joining it at the same time"));
  }
}

std::string Session::security_refusals() const {
  const std::string m = dds_log::security_messages_since(started_);
  if (m.empty()) return "";
  return "; meanwhile DDS Security refused a participant or a handshake (a node without a certificate and "
         "permissions signed by this run's CA, or whose permissions do not allow it here): " +
         m;
}

std::string Session::describe(const std::string& node) const {
  if (auto it = bound_.find(node); it != bound_.end()) return describe(it->second);
  return node;
}

void Session::check_peers() {
  for (const auto& node : watched_)
    if (gone_.count(node)) {
      // A peer that leaves before the run started may have refused a run id in use (the
      // peer it joined with belongs to a second run started with a running run's id): look for
      // a process of this node's name on the run id, for up to one lease (its discovery).
      if (!running_) {
        const auto t0 = std::chrono::steady_clock::now();
        while (alive_processes(options_.node).empty() && seconds_since(t0) < options_.lease_s) {
          waitset_.wait(0.05);
          scan_announcements();
        }
        for (const NodeProcess& r : alive_processes(options_.node))
          refuse_run(describe(r) + " is running it (and " + describe(node) + ", which this node joined, left)");
      }
      throw PeerLost(node, options_.node + ": lost " + describe(node) + ": its DDS liveliness (lease " +
                               seconds(options_.lease_s) + " s) ended without a STOP on " + where() +
                               "; it was killed, crashed, hung or lost its network (or this node itself was stopped "
                               "or cut off for longer than the lease): see its log");
    }
}

void Session::await_peers(const std::vector<std::string>& peers, double timeout_s, bool need_ready) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    scan_announcements();
    check_rivals();
    std::string missing;
    for (const auto& p : peers) {
      NodeProcess chosen;
      if (auto b = bound_.find(p); b != bound_.end()) {
        chosen = b->second;
      } else {
        const std::vector<NodeProcess> candidates = alive_processes(p);
        if (candidates.empty()) {
          // A process of p that announced another configuration and has left before this node
          // read its announcement alive (it refused this node first and exited, which on a loaded
          // machine can come before this node's next scan) is refused all the same: which of two
          // mismatched nodes reads the other first must not turn a refusal into "did not appear".
          for (const auto& [key, st] : processes_)
            if (key.node == p && !st.alive && !(key == me_) && mismatched(st.announcement)) {
              const NodeProcess gone = key;
              const Announcement a = st.announcement;  // copies: refusing scans the announcements again
              refuse_configuration(peers, gone, a, /*left=*/true);
            }
          missing += (missing.empty() ? "" : ", ") + p;
          continue;
        }
        if (candidates.size() > 1) {
          std::string list;
          for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + describe(c);
          refuse_run(std::to_string(candidates.size()) + " " + p + " processes announce it: " + list);
        }
        chosen = candidates.front();
      }
      const Announcement& a = processes_.at(chosen).announcement;
      // A peer that runs with another process of my name belongs to another run of this id.
      if (!a.peers.empty() && std::find(a.peers.begin(), a.peers.end(), me_) == a.peers.end()) {
        std::string with;
        for (const auto& q : a.peers) with += (with.empty() ? "" : ", ") + describe(q);
        refuse_run(describe(chosen) + " runs it with " + with);
      }
      if (need_ready && !a.ready) {
        missing += (missing.empty() ? "" : ", ") + p;
        continue;
      }
      if (mismatched(a)) refuse_configuration(peers, chosen, a, /*left=*/false);
      // From here on this node takes p's samples only from this process, and watches it.
      bound_[p] = chosen;
      announced_[p] = a;
      watched_.insert(p);
    }
    check_peers();
    if (missing.empty()) return;
    const double left = timeout_s - seconds_since(t0);
    if (left <= 0)
      throw TransportError(options_.node + ": " + missing + (need_ready ? " did not become ready" : " did not appear") +
                           " within " + seconds(timeout_s) + " s on " + where() +
                           " (start every node with the same --domain, --run-id and --dds-profile; see its log)" +
                           security_refusals());
    waitset_.wait(std::min(left, 0.1));
  }
}

bool Session::mismatched(const Announcement& a) const {
  return a.config_hash != options_.config_hash || a.mode != options_.mode;
}

void Session::refuse_configuration(const std::vector<std::string>& peers, const NodeProcess& p, const Announcement& a,
                                   bool left) {
  std::vector<std::string> others;  // a process that has left cannot be told
  for (const auto& q : peers)
    if (!(left && q == p.node)) others.push_back(q);
  deliver_announcement(others, 2.0);
  if (!left) {
    // The mismatch is mutual: once the refused process has read this node's announcement it
    // refuses this node too and leaves. Stay until it has (at most a lease), so that it refuses by
    // the hash instead of finding no live announcement and waiting for one to appear. Matched and
    // acknowledged is not enough: measured under load, a refusing fluid_node saw the coupler's
    // reader matched and its acknowledgement wait returned at once, yet the coupler never read the
    // announcement of the fluid, which had left 0.1 s after it started.
    const auto t0 = std::chrono::steady_clock::now();
    auto it = processes_.find(p);
    while (it != processes_.end() && it->second.alive && seconds_since(t0) < options_.lease_s) {
      waitset_.wait(0.05);
      scan_announcements();
      it = processes_.find(p);
    }
  }
  std::string who = describe(p);
  if (left) who.insert(who.size() - 1, ", which announced and has left already");
  if (a.config_hash != options_.config_hash)
    throw ConfigMismatch(options_.node + ": refusing " + who + ": its configuration hash is " + a.config_hash +
                         ", mine is " + options_.config_hash +
                         " (the nodes were started with different case files or --set overrides; "
                         "start all three with the same --config and --set; each writes its resolved "
                         "configuration to the run folder)");
  throw ConfigMismatch(options_.node + ": refusing " + who + ": it runs '" + a.mode + "' on the bus, I run '" +
                       options_.mode + "'");
}

void Session::deliver_announcement(const std::vector<std::string>& peers, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  // Wait (briefly) for the peers that have not announced yet, so that they hear of this node.
  for (;;) {
    scan_announcements();
    const bool all = std::all_of(peers.begin(), peers.end(),
                                 [&](const std::string& p) { return bound_.count(p) > 0 || !alive_processes(p).empty(); });
    if (all || seconds_since(t0) >= timeout_s) break;
    waitset_.wait(std::min(0.05, timeout_s - seconds_since(t0)));
  }
  // Then until every participant that announces on this run id has a reader matched to this
  // announcement, and every matched reader acknowledged it: at most a lease. (A count of matched
  // readers is not enough: the reader of a process not yet counted here, e.g. a third node, can
  // match first, and this node would leave before the peer it refuses received its announcement.)
  const auto t1 = std::chrono::steady_clock::now();
  const double ack_s = std::max(1.0, options_.lease_s);
  while (!announcement_matched_by_every_process() && seconds_since(t1) < ack_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    scan_announcements();
  }
  const double left = std::max(0.0, ack_s - seconds_since(t1));
  dds_wait_for_acks(announce_writer_.get(), static_cast<dds_duration_t>(left * 1e9));
}

bool Session::announcement_matched_by_every_process() const {
  using Guid = std::array<std::uint8_t, sizeof(dds_guid_t::v)>;
  // The participants of the endpoints matched to `entity`: the remote readers of a writer, or the
  // remote writers of a reader.
  const auto participants = [](dds_entity_t entity, bool writer) {
    std::vector<dds_instance_handle_t> handles(16);
    const auto list = [&] {
      return writer ? dds_get_matched_subscriptions(entity, handles.data(), handles.size())
                    : dds_get_matched_publications(entity, handles.data(), handles.size());
    };
    dds_return_t n = list();
    if (n > static_cast<dds_return_t>(handles.size())) {
      handles.resize(static_cast<std::size_t>(n));
      n = list();
    }
    std::set<Guid> out;
    for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(handles.size()); ++i) {
      dds_builtintopic_endpoint_t* e = writer ? dds_get_matched_subscription_data(entity, handles[i])
                                              : dds_get_matched_publication_data(entity, handles[i]);
      if (e == nullptr) continue;  // gone meanwhile
      Guid g;
      std::memcpy(g.data(), e->participant_key.v, g.size());
      out.insert(g);
      dds_builtintopic_free_endpoint(e);
    }
    return out;
  };
  const std::set<Guid> reading = participants(announce_writer_.get(), true);
  // Every participant that announces on this run id (its announcement writer matched this node's
  // reader, whether or not its announcement was read yet) must read this node's announcement.
  for (const Guid& g : participants(announce_reader_.get(), false))
    if (reading.count(g) == 0) return false;
  return true;
}

void Session::await_endpoints(double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& e : endpoints_) {
    const std::size_t want = e->expects().peers.size();
    while (e->matched() < want) {
      scan_announcements();
      check_peers();
      if (seconds_since(t0) > timeout_s)
        throw TransportError(options_.node + ": topic '" + e->topic_name() + "': " + std::to_string(e->matched()) +
                             " of " + std::to_string(want) + (e->is_reader() ? " writer(s)" : " reader(s)") + " of " +
                             e->expects().names() + " matched within " + seconds(timeout_s) + " s on " +
                             where() + " (incompatible QoS or a node of another version?)" + security_refusals());
      waitset_.wait(0.002);
    }
  }
}

void Session::wait_until(const std::function<bool()>& ready, double timeout_s, const std::string& what) {
  struct Waiting {
    std::atomic<bool>& flag;
    explicit Waiting(std::atomic<bool>& f) : flag(f) { flag = true; }
    ~Waiting() { flag = false; }
  } waiting(waiting_);
  ++wait_entries_;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    for (const auto& e : endpoints_) e->drain();
    if (ready()) return;
    scan_announcements();
    check_peers();
    const double left = timeout_s - seconds_since(t0);
    if (left <= 0)
      throw TransportError(options_.node + ": timed out after " + seconds(timeout_s) + " s waiting for " + what +
                           " on " + where() + " (raise [coupler] node_timeout_s if the node is merely slow)" +
                           security_refusals());
    waitset_.wait(left);
  }
}

}  // namespace aero::transport
