#include "transport/session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <unistd.h>

#include "transport/dds_log.hpp"
#include "transport/error.hpp"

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
  Announcement a{options_.node, options_.run_id, options_.config_hash, options_.mode,
                 static_cast<std::int32_t>(getpid()), host_name(), ready};
  const aero_bus_Announcement c = Wire<Announcement>::view(a);
  check_dds(dds_write(announce_writer_.get(), &c), options_.node + ": cannot publish its announcement on " + where());
}

void Session::scan_announcements() {
  dds_liveliness_changed_status_t lc{};
  dds_get_liveliness_changed_status(announce_reader_.get(), &lc);  // resets the status
  constexpr int kBatch = 16;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  // read, not take: the announcements stay, and their instance states say who is alive.
  const dds_return_t n = dds_read(announce_reader_.get(), samples, infos, kBatch, kBatch);
  check_dds(n, options_.node + ": cannot read announcements on " + where());
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* c = static_cast<const aero_bus_Announcement*>(samples[i]);
    std::string node = c->node ? c->node : "";
    if (node.empty()) {
      if (auto it = writer_node_.find(infos[i].publication_handle); it != writer_node_.end()) node = it->second;
    }
    if (infos[i].valid_data) {
      Announcement a = Wire<Announcement>::from_c(*c);
      if (a.run_id != options_.run_id) continue;
      writer_node_[infos[i].publication_handle] = a.node;
      announced_[a.node] = std::move(a);
    }
    if (!node.empty() && node != options_.node && infos[i].instance_state != DDS_IST_ALIVE &&
        announced_.count(node))
      gone_.insert(node);
  }
  if (n > 0) dds_return_loan(announce_reader_.get(), samples, n);
  // The liveliness status names the writer whose liveliness changed last.
  if (lc.not_alive_count_change > 0)
    if (auto it = writer_node_.find(lc.last_publication_handle); it != writer_node_.end() && it->second != options_.node)
      gone_.insert(it->second);
}

std::string Session::security_refusals() const {
  const std::string m = dds_log::security_messages_since(started_);
  if (m.empty()) return "";
  return "; meanwhile DDS Security refused a participant or a handshake (a node without a certificate and "
         "permissions signed by this run's CA, or whose permissions do not allow it here): " + m;
}

std::string Session::describe(const std::string& node) const {
  if (auto it = announced_.find(node); it != announced_.end())
    return node + " (pid " + std::to_string(it->second.pid) + " on " + it->second.host + ")";
  return node;
}

void Session::check_peers() {
  for (const auto& node : watched_)
    if (gone_.count(node))
      throw PeerLost(node, options_.node + ": lost " + describe(node) + ": its DDS liveliness (lease " +
                               seconds(options_.lease_s) + " s) ended without a STOP on " + where() +
                               "; it was killed, crashed, hung or lost its network (or this node itself was stopped "
                               "or cut off for longer than the lease): see its log");
}

void Session::await_peers(const std::vector<std::string>& peers, double timeout_s, bool need_ready) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    scan_announcements();
    std::string missing;
    for (const auto& p : peers) {
      auto it = announced_.find(p);
      if (it == announced_.end() || (need_ready && !it->second.ready)) {
        missing += (missing.empty() ? "" : ", ") + p;
        continue;
      }
      const Announcement& a = it->second;
      if (a.config_hash != options_.config_hash || a.mode != options_.mode) deliver_announcement(peers, 2.0);
      if (a.config_hash != options_.config_hash)
        throw ConfigMismatch(options_.node + ": refusing " + describe(p) + ": its configuration hash is " +
                             a.config_hash + ", mine is " + options_.config_hash +
                             " (the nodes were started with different case files or --set overrides; "
                             "start all three with the same --config and --set; each writes its resolved "
                             "configuration to the run folder)");
      if (a.mode != options_.mode)
        throw ConfigMismatch(options_.node + ": refusing " + describe(p) + ": it runs '" + a.mode +
                             "' on the bus, I run '" + options_.mode + "'");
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

void Session::deliver_announcement(const std::vector<std::string>& peers, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  // Wait (briefly) for the peers that have not announced yet, so that they hear of this node.
  for (;;) {
    scan_announcements();
    const bool all = std::all_of(peers.begin(), peers.end(), [&](const std::string& p) { return announced_.count(p) > 0; });
    if (all || seconds_since(t0) >= timeout_s) break;
    waitset_.wait(std::min(0.05, timeout_s - seconds_since(t0)));
  }
  // Then until every node that announced has matched this announcement and acknowledged it.
  const auto t1 = std::chrono::steady_clock::now();
  const double ack_s = 1.0;
  dds_publication_matched_status_t st{};
  // (this node's own reader counts: it matches locally and is among the announced)
  while (dds_get_publication_matched_status(announce_writer_.get(), &st) == DDS_RETCODE_OK &&
         st.current_count < announced_.size() && seconds_since(t1) < ack_s)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const double left = std::max(0.0, ack_s - seconds_since(t1));
  dds_wait_for_acks(announce_writer_.get(), static_cast<dds_duration_t>(left * 1e9));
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
