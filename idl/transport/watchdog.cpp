#include "idl/transport/watchdog.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "idl/transport/coupling.hpp"
#include "idl/transport/error.hpp"
#include "idl/transport/qos.hpp"
#include "idl/transport/wire.hpp"

namespace aero::transport {

namespace {

std::mutex g_words_mutex;
std::function<void(const std::string&, const std::string&)> g_last_words;

void say_last_words(const std::string& node, const std::string& message) {
  const std::lock_guard<std::mutex> lock(g_words_mutex);
  if (g_last_words) {
    g_last_words(node, message);
  } else {
    std::fprintf(stderr, "[%s] ERROR %s\n", node.c_str(), message.c_str());
  }
  std::fflush(stderr);
}

}  // namespace

void set_last_words(std::function<void(const std::string& node, const std::string& message)> f) {
  const std::lock_guard<std::mutex> lock(g_words_mutex);
  g_last_words = std::move(f);
}

Watchdog::Watchdog(Participant& participant, const std::string& node, double lease_s, double grace_s)
    : node_(node), where_(participant.where()), lease_s_(lease_s), grace_s_(grace_s) {
  const Qos bulk = make_qos(QosKind::bulk, lease_s), latched = make_qos(QosKind::latched, lease_s);
  const dds_entity_t commands = participant.topic(topics::kCommand, Wire<Command>::descriptor());
  const dds_entity_t announcements = participant.topic(kAnnouncementTopic, Wire<Announcement>::descriptor());
  const dds_log::Mark before = dds_log::mark();
  commands_ = Entity(participant.checked_endpoint(dds_create_reader(participant.subscriber(), commands, bulk.get(), nullptr),
                                                  false, topics::kCommand, before));
  announcements_ = Entity(participant.checked_endpoint(
      dds_create_reader(participant.subscriber(), announcements, latched.get(), nullptr), false, kAnnouncementTopic,
      before));
  check_dds(dds_set_status_mask(commands_.get(), DDS_DATA_AVAILABLE_STATUS), "watchdog: command reader status mask");
  check_dds(dds_set_status_mask(announcements_.get(), DDS_DATA_AVAILABLE_STATUS | DDS_LIVELINESS_CHANGED_STATUS),
            "watchdog: announcement reader status mask");
  waitset_ = Entity(check_dds(dds_create_waitset(participant.get()), "watchdog: cannot create a DDS waitset"));
  check_dds(dds_waitset_attach(waitset_.get(), commands_.get(), 0), "watchdog: waitset");
  check_dds(dds_waitset_attach(waitset_.get(), announcements_.get(), 0), "watchdog: waitset");
}

Watchdog::~Watchdog() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  // The waitset before the readers attached to it.
  waitset_.reset();
}

void Watchdog::arm(const NodeProcess& coupler, const std::atomic<std::uint64_t>& entries,
                   const std::atomic<bool>& waiting) {
  if (thread_.joinable()) return;
  coupler_ = coupler;
  entries_ = &entries;
  waiting_ = &waiting;
  thread_ = std::thread([this] { run(); });
}

std::string Watchdog::reason() {
  std::string why;
  constexpr int kBatch = 64;
  std::vector<void*> samples(kBatch, nullptr);
  std::vector<dds_sample_info_t> infos(kBatch);
  for (;;) {
    const dds_return_t n = dds_take(commands_.get(), samples.data(), infos.data(), kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[static_cast<std::size_t>(i)].valid_data) continue;
      const auto* c = static_cast<const aero_bus_Command*>(samples[static_cast<std::size_t>(i)]);
      if (c->kind != aero_bus_CMD_ABORT) continue;
      const std::string target = c->target ? c->target : "";
      const std::string host = c->header.sender_host ? c->header.sender_host : "";
      if ((target.empty() || target == node_) && host == coupler_.host && c->header.sender_pid == coupler_.pid)
        why = "the coupler aborted the run: " + std::string(c->reason && *c->reason ? c->reason : "(no reason given)");
    }
    dds_return_loan(commands_.get(), samples.data(), n);
    if (n < kBatch) break;
  }
  if (!why.empty()) return why;
  // The coupler's process instance: not alive once its writer lost liveliness or left.
  dds_liveliness_changed_status_t lc{};
  dds_get_liveliness_changed_status(announcements_.get(), &lc);  // resets the status
  const dds_return_t n = dds_read(announcements_.get(), samples.data(), infos.data(), kBatch, kBatch);
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* a = static_cast<const aero_bus_Announcement*>(samples[static_cast<std::size_t>(i)]);
    const bool is_coupler = a->node && coupler_.node == a->node && a->host && coupler_.host == a->host &&
                            a->pid == coupler_.pid;
    if (is_coupler && infos[static_cast<std::size_t>(i)].instance_state != DDS_IST_ALIVE) {
      char lease[32];
      std::snprintf(lease, sizeof lease, "%g", lease_s_);
      why = "lost " + coupler_.node + " (pid " + std::to_string(coupler_.pid) + " on " + coupler_.host +
            "): its DDS liveliness (lease " + lease + " s) ended without a STOP on " + where_;
    }
  }
  if (n > 0) dds_return_loan(announcements_.get(), samples.data(), n);
  return why;
}

void Watchdog::run() {
  std::string why;
  auto seen = std::chrono::steady_clock::now();
  std::uint64_t entries_then = 0;
  while (!stop_ && !disarmed_) {
    dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(100));
    if (why.empty()) {
      why = reason();
      if (why.empty()) continue;
      seen = std::chrono::steady_clock::now();
      entries_then = entries_->load();
    }
    // The node came back to the bus since: it sees the same and stops by itself, unless it
    // found more work queued; then give it another grace period.
    if (waiting_->load() || entries_->load() != entries_then) {
      seen = std::chrono::steady_clock::now();
      entries_then = entries_->load();
      continue;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - seen).count() < grace_s_) continue;
    if (disarmed_) break;
    say_last_words(node_, why + " (" + node_ + " was computing: stopped without finishing it)");
    std::_Exit(code(ExitCode::peer));
  }
}

}  // namespace aero::transport
