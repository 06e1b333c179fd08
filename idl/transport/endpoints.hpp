#pragma once
// Typed writers and readers of the coupling topics over the C API.
//
// Writer<M>: writes C++ messages without copying them (the C view points into M); waits until
// the readers it expects have matched, with a timeout and a message naming who is missing.
//
// Reader<M>: on every wake-up drain() takes ALL samples out of DDS into its inbox, dropping those
// of another run (run id) and those of a process the node does not run with (a second run of the
// same run id); take(step, subiteration, sender) then returns the current one and drops the
// stale ones (earlier step or subiteration), so that nothing stale or foreign is ever used.
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <type_traits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "idl/transport/error.hpp"
#include "idl/transport/participant.hpp"
#include "idl/transport/qos.hpp"
#include "idl/transport/wire.hpp"

namespace aero::transport {

/// What an endpoint must be matched with before the run starts.
struct Expectation {
  std::vector<std::string> peers;  ///< the nodes on the other side (their count is what matters)
  [[nodiscard]] std::string names() const {
    std::string s;
    for (const auto& p : peers) s += (s.empty() ? "" : ", ") + p;
    return s;
  }
};

/// The untyped part every endpoint shares (for Session's bookkeeping).
class EndpointBase {
 public:
  virtual ~EndpointBase() = default;
  [[nodiscard]] virtual std::size_t matched() const = 0;
  [[nodiscard]] virtual bool is_reader() const = 0;
  /// Takes every available sample into the inbox (readers); returns how many were kept.
  virtual std::size_t drain() { return 0; }
  /// Readers: samples dropped so far as foreign (another run or process) or stale.
  [[nodiscard]] virtual std::size_t dropped() const { return 0; }
  /// Readers: samples that arrived with a (step, subiteration) not later than the previous one
  /// from the same sender (a duplicate or a reordering; meaningful on data topics, where each
  /// exchange writes one sample).
  [[nodiscard]] virtual std::size_t repeated() const { return 0; }
  [[nodiscard]] const std::string& topic_name() const { return topic_name_; }
  [[nodiscard]] const Expectation& expects() const { return expects_; }
  [[nodiscard]] dds_entity_t entity() const { return entity_.get(); }

 protected:
  EndpointBase(std::string topic_name, Expectation expects)
      : topic_name_(std::move(topic_name)), expects_(std::move(expects)) {}
  std::string topic_name_;
  Expectation expects_;
  Entity entity_;
};

template <class M>
class Writer final : public EndpointBase {
 public:
  Writer(Participant& p, const std::string& topic, QosKind kind, double lease_s, Expectation expects = {})
      : EndpointBase(topic, std::move(expects)), where_(p.where()) {
    const Qos q = make_qos(kind, lease_s);
    const dds_entity_t t = p.topic(topic, Wire<M>::descriptor());
    const dds_log::Mark before = dds_log::mark();
    entity_ = Entity(p.checked_endpoint(dds_create_writer(p.publisher(), t, q.get(), nullptr), true, topic, before));
  }

  /// Publishes `m` (blocks at most the reliability max_blocking_time when the readers lag).
  void write(const M& m) {
    const typename Wire<M>::C c = Wire<M>::view(m);
    check_dds(dds_write(entity_.get(), &c), "cannot write to topic '" + topic_name_ + "' on " + where_);
  }

  [[nodiscard]] std::size_t matched() const override {
    dds_publication_matched_status_t st{};
    check_dds(dds_get_publication_matched_status(entity_.get(), &st), "publication matched status of " + topic_name_);
    return st.current_count;
  }
  [[nodiscard]] bool is_reader() const override { return false; }

  /// Waits until at least `n` readers matched; throws TransportError after `timeout_s` [s].
  void wait_for_readers(std::size_t n, double timeout_s) const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (matched() < n) {
      if (std::chrono::steady_clock::now() > deadline)
        throw TransportError("topic '" + topic_name_ + "': " + std::to_string(matched()) + " of " + std::to_string(n) +
                             " expected reader(s) (" + expects_.names() + ") matched within " +
                             std::to_string(timeout_s) + " s on " + where_);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  /// Waits until every matched reader acknowledged every sample written; false on timeout.
  bool wait_for_acks(double timeout_s) {
    return dds_wait_for_acks(entity_.get(), static_cast<dds_duration_t>(std::llround(timeout_s * 1e9))) == DDS_RETCODE_OK;
  }

 private:
  std::string where_;
};

/// Which sample a consumer wants; an empty sender accepts any.
struct SampleKey {
  std::int32_t step = 0;
  std::int32_t subiteration = 0;
  std::string sender;
};

template <class M>
class Reader final : public EndpointBase {
 public:
  /// `bound`: peer node -> the process this node runs with (Session's); a sample whose sender is
  /// bound to another process is dropped as foreign. Null: no such filter.
  Reader(Participant& p, const std::string& topic, QosKind kind, double lease_s, Expectation expects = {},
         const std::map<std::string, NodeProcess>* bound = nullptr)
      : EndpointBase(topic, std::move(expects)), run_id_(p.options().run_id), where_(p.where()), bound_(bound) {
    const Qos q = make_qos(kind, lease_s);
    const dds_entity_t t = p.topic(topic, Wire<M>::descriptor());
    const dds_log::Mark before = dds_log::mark();
    entity_ = Entity(p.checked_endpoint(dds_create_reader(p.subscriber(), t, q.get(), nullptr), false, topic, before));
    condition_ = Entity(check_dds(dds_create_readcondition(entity_.get(), DDS_ANY_STATE),
                                  "cannot create a read condition on topic '" + topic + "'"));
  }

  [[nodiscard]] dds_entity_t condition() const { return condition_.get(); }

  [[nodiscard]] std::size_t matched() const override {
    dds_subscription_matched_status_t st{};
    check_dds(dds_get_subscription_matched_status(entity_.get(), &st), "subscription matched status of " + topic_name_);
    return st.current_count;
  }
  [[nodiscard]] bool is_reader() const override { return true; }

  /// Takes every sample out of DDS (loaned, copied, returned). Samples of another run and
  /// invalid samples (instance state changes) are dropped. Returns the number kept.
  std::size_t drain() override {
    constexpr int kBatch = 16;
    std::size_t kept = 0;
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(entity_.get(), samples, infos, kBatch, kBatch);
      check_dds(n, "cannot take samples of topic '" + topic_name_ + "' on " + where_);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        M m = Wire<M>::from_c(*static_cast<const typename Wire<M>::C*>(samples[i]));
        if (run_of(m) != run_id_ || !from_bound_process(m)) {
          ++dropped_;
          continue;
        }
        count_arrival(m);
        inbox_.push_back(std::move(m));
        ++kept;
      }
      if (n > 0) dds_return_loan(entity_.get(), samples, n);
      if (n < kBatch) break;
    }
    return kept;
  }

  /// The first inbox sample of (step, subiteration[, sender]); stale samples (earlier step, or the
  /// same step and an earlier subiteration, from that sender) are dropped. Call drain() first.
  std::optional<M> take(const SampleKey& key) {
    std::optional<M> out;
    for (auto it = inbox_.begin(); it != inbox_.end();) {
      const SampleHeader& h = it->header;
      const bool from = key.sender.empty() || h.sender == key.sender;
      const bool stale = h.step < key.step || (h.step == key.step && h.subiteration < key.subiteration);
      if (from && stale) {
        ++dropped_;
        it = inbox_.erase(it);
      } else if (from && !out && h.step == key.step && h.subiteration == key.subiteration) {
        out = std::move(*it);
        it = inbox_.erase(it);
      } else {
        ++it;
      }
    }
    return out;
  }

  /// The first inbox sample for which `pred` holds, removed from the inbox. Call drain() first.
  template <class Pred>
  std::optional<M> take_first(Pred&& pred) {
    for (auto it = inbox_.begin(); it != inbox_.end(); ++it)
      if (pred(*it)) {
        M m = std::move(*it);
        inbox_.erase(it);
        return m;
      }
    return std::nullopt;
  }

  /// The oldest inbox sample, whatever its step (commands, announcements). Call drain() first.
  std::optional<M> take_next() {
    if (inbox_.empty()) return std::nullopt;
    M m = std::move(inbox_.front());
    inbox_.pop_front();
    return m;
  }

  [[nodiscard]] std::size_t pending() const { return inbox_.size(); }
  [[nodiscard]] std::size_t dropped() const override { return dropped_; }
  [[nodiscard]] std::size_t repeated() const override { return repeated_; }

 private:
  /// False when the sample's sender is bound to another process (another run of this run id).
  bool from_bound_process(const M& m) const {
    if constexpr (std::is_same_v<M, Announcement>) {
      return true;
    } else {
      if (!bound_) return true;
      const auto it = bound_->find(m.header.sender);
      return it == bound_->end() || (it->second.host == m.header.sender_host && it->second.pid == m.header.sender_pid);
    }
  }
  void count_arrival(const M& m) {
    if constexpr (!std::is_same_v<M, Announcement>) {
      const std::pair<std::int32_t, std::int32_t> key{m.header.step, m.header.subiteration};
      auto [it, first] = last_arrival_.try_emplace(m.header.sender, key);
      if (!first) {
        if (key <= it->second) ++repeated_;
        it->second = key;
      }
    }
  }
  static const std::string& run_of(const Announcement& a) { return a.run_id; }
  template <class T>
  static const std::string& run_of(const T& m) {
    return m.header.run_id;
  }

  std::string run_id_;
  std::string where_;
  const std::map<std::string, NodeProcess>* bound_;
  Entity condition_;
  std::deque<M> inbox_;
  std::size_t dropped_ = 0;
  std::size_t repeated_ = 0;
  std::map<std::string, std::pair<std::int32_t, std::int32_t>> last_arrival_;  // sender -> (step, subiteration)
};

}  // namespace aero::transport
